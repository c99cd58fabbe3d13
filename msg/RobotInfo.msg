# One robot of the scene: its name, model, base pose (world frame) and joints in scene order.
string name
string model
geometry_msgs/Pose base
string[] joint_names
float64[] lower_limits
float64[] upper_limits
