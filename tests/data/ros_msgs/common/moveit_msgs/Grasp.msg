# moveit_msgs/Grasp: a grasp for a particular end effector.
string id
# the hand posture before the grasp (positions are used)
trajectory_msgs/JointTrajectory pre_grasp_posture
# the hand posture of the grasp (positions and efforts are used)
trajectory_msgs/JointTrajectory grasp_posture
# the pose of the end effector's "parent_link", not of a link in the end effector
geometry_msgs/PoseStamped grasp_pose
float64 grasp_quality
GripperTranslation pre_grasp_approach
GripperTranslation post_grasp_retreat
GripperTranslation post_place_retreat
# the maximum contact force to use while grasping (<=0 to disable)
float32 max_contact_force
string[] allowed_touch_objects
