# armada named poses for panda_cage: ours. The Panda's ready pose, and poses found with `armada ik`
# that put panda_hand in the cage (deep and at its mouth) and around it
# (pointing into the opening, or down).
# All ordered pairs of the twelve are the single-arm planning benchmark's instances.
environment: panda_cage
robot_order: [panda0]
poses:
  ready:
  - [0.0000, -0.7850, 0.0000, -2.3560, 0.0000, 1.5710, 0.7850]
  inside_low_left:
  - [-0.0732, 0.1417, 0.2489, -2.0912, -2.8651, 2.4586, 0.5335]
  inside_high_right:
  - [-1.9920, -1.6302, 1.3593, -2.0804, 2.9331, 2.1948, 2.6202]
  inside_low_right:
  - [1.1841, 1.0044, -1.5030, -2.1649, 2.9671, 2.2128, 1.9069]
  inside_high_left:
  - [1.8891, -1.2794, -1.4151, -2.1267, -2.8337, 2.2485, -0.7528]
  mouth_left:
  - [0.8021, -0.2075, -0.6931, -2.4537, -2.9663, 2.3958, 0.5231]
  mouth_right:
  - [1.4892, -1.7380, -1.3921, -2.3682, -2.8540, 2.4054, -1.1532]
  front:
  - [0.3545, -0.9590, -0.3906, -2.8491, -2.8464, 2.7305, 0.1942]
  above:
  - [0.0067, 0.1604, 0.0170, -0.8457, -0.0032, 1.0060, 0.8071]
  side_left:
  - [0.0010, -0.8549, 1.3468, -2.2109, 0.8654, 1.8313, 1.7294]
  side_right:
  - [0.0164, -0.8930, -1.1779, -2.0374, -0.8033, 1.5865, -0.1687]
  behind:
  - [-0.0874, -1.7592, 0.4120, -1.8794, 1.3349, 0.4165, 1.9300]
