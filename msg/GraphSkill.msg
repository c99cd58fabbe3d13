# A skill of a multi-modal temporal plan graph: robot's nodes first..last run by its controller as
# one unit (no edge enters or leaves them in the middle).
int32 robot
int32 first
int32 last
string name
