# armada named poses for panda_shelf: ours. The Panda's ready pose, and poses found with `armada ik`
# that put panda_hand in the shelf's six compartments and around it
# (pointing into the opening, or down).
# All ordered pairs of the twelve are the single-arm planning benchmark's instances.
environment: panda_shelf
robot_order: [panda0]
poses:
  ready:
  - [0.0000, -0.7850, 0.0000, -2.3560, 0.0000, 1.5710, 0.7850]
  low_left:
  - [0.0197, 0.5021, 0.3157, -1.7393, -2.6986, 2.3958, 0.2932]
  low_right:
  - [-1.3061, 1.7750, 1.6710, -1.5288, -2.9413, 2.9200, -1.2039]
  middle_left:
  - [0.0251, 0.3323, 0.2345, -1.2575, -1.6881, 2.8933, -0.7426]
  middle_right:
  - [-1.0935, 0.6097, 1.1138, -1.4203, -0.4364, 3.2696, -2.4634]
  top_left:
  - [0.1687, 0.3918, 0.2635, -0.7019, -0.7905, 2.5449, -1.7687]
  top_right:
  - [-0.1150, 0.4023, -0.3672, -0.6932, 0.8584, 2.5287, -2.9576]
  side_left:
  - [0.0138, 0.1365, 1.0715, -1.8033, -0.1253, 1.8667, 1.9034]
  side_right:
  - [-0.0141, 0.1364, -1.0712, -1.8033, 0.1252, 1.8667, -0.3326]
  front_low:
  - [0.6204, -0.7737, -0.6573, -2.8192, -2.9671, 2.4945, 0.2019]
  front_high:
  - [0.9206, -0.6481, -0.3855, -1.5244, -0.9478, 2.3875, -1.8401]
  back_left:
  - [-0.2290, -0.8573, 0.7593, -1.1930, 0.9082, 0.7210, 1.8787]
