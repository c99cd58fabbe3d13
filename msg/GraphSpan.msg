# A stretch of one robot's nodes in a multi-modal temporal plan graph: its phases first..last-1
# (a phase runs from reaching a node to reaching the next). As a touch: the robot may touch
# `object` then (closing in on it, or leaving it just released); as a line: one of the straight
# moves the task asks for (object empty), kept as planned by TPG shortcutting.
int32 robot
int32 first
int32 last
string object
