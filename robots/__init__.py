"""Robot models and inverse kinematics for the sample manipulators."""

# Here rather than in robots.ik, so the command line lists them without importing numpy.
IK_BACKENDS = ("pinocchio", "mink")
