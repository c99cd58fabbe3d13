# An obstacle in the world frame: a shape_msgs/SolidPrimitive BOX (dimensions [x, y, z], full
# extents), SPHERE ([radius]) or CYLINDER ([height, radius], axis = local z), or our own CAPSULE
# (type = CAPSULE, dimensions [length between the cap centres, radius], axis = local z).
uint8 CAPSULE = 100
string name
shape_msgs/SolidPrimitive shape
geometry_msgs/Pose pose
