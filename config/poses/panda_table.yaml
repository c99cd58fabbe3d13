# armada named poses for panda_table: ours. The Panda's ready pose, and poses found with `armada ik`
# that put panda_hand under the table top, above the objects on it, and around it (pointing
# into the opening, or down).
# All ordered pairs of the twelve are the single-arm planning benchmark's instances.
environment: panda_table
robot_order: [panda0]
poses:
  ready:
  - [0.0000, -0.7850, 0.0000, -2.3560, 0.0000, 1.5710, 0.7850]
  under_left:
  - [-1.7760, -1.8317, 1.7260, -1.8412, 0.4279, 3.6538, -0.9394]
  under_right:
  - [1.0962, 1.7859, -1.5418, -1.8329, -2.9572, 2.4044, 2.3978]
  under_deep:
  - [-2.3417, -1.8219, 1.5853, -1.3899, 0.3302, 3.7432, -0.8890]
  above_cup:
  - [0.1982, 0.2951, 0.4838, -0.9412, -0.1451, 1.2075, 1.3979]
  above_can:
  - [-0.1072, 0.0439, -0.5002, -1.3203, 0.0214, 1.3590, 0.1826]
  between:
  - [0.1428, 0.4542, 0.2366, -0.8454, -0.1073, 1.2901, 1.1118]
  far:
  - [-0.0463, 0.0242, -0.1552, -1.1942, 0.0040, 1.2181, 0.5853]
  side_left:
  - [0.1665, 0.2976, 1.0372, -2.2316, -0.3637, 2.3525, 2.2312]
  side_right:
  - [-0.1663, 0.2977, -1.0375, -2.2316, 0.3638, 2.3525, -0.6605]
  behind:
  - [0.6564, -1.8231, 0.2944, -2.0974, 0.8439, 0.3855, 2.1722]
  high:
  - [0.0027, -0.1575, 0.0220, -0.8458, 0.0054, 0.6883, 0.8139]
