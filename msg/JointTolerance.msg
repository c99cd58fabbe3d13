# A tolerance on one joint, as control_msgs/JointTolerance has it (Debian 12 ships no
# control_msgs). 0: the controller's default; negative: no tolerance.
string name
float64 position
float64 velocity
float64 acceleration
