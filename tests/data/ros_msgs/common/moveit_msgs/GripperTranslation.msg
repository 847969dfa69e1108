# moveit_msgs/GripperTranslation: a translation of the gripper.
geometry_msgs/Vector3Stamped direction
float32 desired_distance
float32 min_distance
