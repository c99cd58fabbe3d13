# A collision pair whose checking differs from the default (the SRDF's self pairs; every robot
# pair and every robot-obstacle pair checked), named as SetCollisionPair.srv names parts:
# "robot/link" and "robot/link", "robot" and "robot", or "robot" and "OBSTACLE".
string first
string second
bool enabled
