# A robot's goal as the pose of one of its links (the link's frame, in the world frame), solved
# by collision-free inverse kinematics within the joint limits (damped least squares from the
# seed, then random restarts).
string robot
string link
geometry_msgs/Pose pose
float64 position_tolerance     # m; 0: 1e-4 (0.1 mm)
float64 orientation_tolerance  # rad; 0: 1e-3 (1 mrad); pi or more: the position alone
