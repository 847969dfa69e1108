"""Robot models (robot files, Pinocchio and MuJoCo from the same URDFs) and inverse kinematics."""

# Here rather than in robots.ik, so the command line lists them without importing numpy.
IK_BACKENDS = ("pinocchio", "mink")
IK_RESTARTS = 40  # restarts after the first attempt: the seed table's nearest poses, then random ones
