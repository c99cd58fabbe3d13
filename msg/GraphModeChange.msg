# A mode change of a multi-modal temporal plan graph: when `robot` reaches `node`, it takes hold
# of `object` (attach: pose = the part in the gripper link's frame) or lets go of it (pose = where
# the plan leaves it, world frame).
int32 robot
int32 node
bool attach
string object
geometry_msgs/Pose pose
