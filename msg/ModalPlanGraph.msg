# A multi-modal temporal plan graph (README, "Assembly tasks"): the arms' temporal plan graph
# with the parts they carry. Executing it along the edges, taking hold of and letting go of each
# part at its nodes, is collision-free whatever the delays (~execute on armada_executor runs it).
armada/TemporalPlanGraph graph
armada/CollisionObject[] objects  # the parts at their sources
armada/GraphModeChange[] changes   # in the plan's order
armada/GraphSkill[] skills
armada/GraphSpan[] touches         # where an arm may touch a part
armada/GraphSpan[] lines           # the task's straight moves
string gripper_link               # holds the parts
string[] gripper_links            # links a held part may touch
