# An object rigidly fixed to a robot link (shape as in CollisionObject.msg; pose in the link's frame).
# allowed_contacts: links of its own robot it may touch (the link it hangs on always may).
string name
string robot
string link
shape_msgs/SolidPrimitive shape
geometry_msgs/Pose pose
string[] allowed_contacts
