# A temporal plan graph (README, "Temporal plan graphs"): per robot its nodes, consecutive ones
# linked implicitly; the type-2 edges between robots. Executing every robot along its nodes while
# respecting the edges is collision-free whatever the delays.
float64 dt
string[] robot_names
# Per robot: joints "robot/joint", one point per node; time_from_start is the node's time in
# the earliest schedule (every node dt after its last predecessor).
trajectory_msgs/JointTrajectory[] robots
# The type-2 edges, four numbers each: i, a, j, b = robot j may not reach its node b before robot
# i has reached its node a (robot indices in scene order, as in the armada-tpg-1 file).
int32[] edges
float64 makespan  # of the earliest schedule
