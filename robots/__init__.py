"""Robot models and inverse kinematics for the sample manipulators."""
