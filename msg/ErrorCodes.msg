# Result codes of armada's services and actions (after MoveIt's MoveItErrorCodes).
int32 val
int32 SUCCESS = 1
int32 FAILURE = 99999
int32 PLANNING_FAILED = -1
int32 INVALID_MOTION_PLAN = -2
int32 CONTROL_FAILED = -4   # a controller refused a motion, failed, or its arm stopped reporting
int32 TIMED_OUT = -6
int32 PREEMPTED = -7
int32 START_STATE_IN_COLLISION = -10
int32 GOAL_IN_COLLISION = -12
int32 INVALID_ROBOT_OR_JOINT = -15
int32 INVALID_REQUEST = -16
int32 INVALID_ROBOT_STATE = -17
int32 NO_IK_SOLUTION = -31   # a link pose out of reach, or reachable only in collision
# armada's own: the safety monitor saw a contact during an execution (every arm was stopped).
int32 COLLISION = -50
