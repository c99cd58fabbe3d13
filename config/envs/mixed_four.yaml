# armada scene (metres, radians; world z up, table top at z = 0.1). Box size = full extents;
# cylinder/capsule axis = local z. Ours: two Pandas (the containing sphere model) and two Kinova
# Gen3s at the corners of a square cell, facing its centre, around a 0.5 m table.
name: mixed_four
robots:
- name: panda0
  model: panda
  base:
    xyz: [0.45, -0.45, 0.1]
    rpy: [0.0, 0.0, 2.356194490]
- name: gen3_0
  model: gen3
  base:
    xyz: [0.45, 0.45, 0.1]
    rpy: [0.0, 0.0, -2.356194490]
- name: panda1
  model: panda
  base:
    xyz: [-0.45, 0.45, 0.1]
    rpy: [0.0, 0.0, -0.785398163]
- name: gen3_1
  model: gen3
  base:
    xyz: [-0.45, -0.45, 0.1]
    rpy: [0.0, 0.0, 0.785398163]
obstacles:
- name: table
  shape: box
  size: [0.5, 0.5, 0.1]
  pose:
    xyz: [0.0, 0.0, 0.05]
    rpy: [0.0, 0.0, 0.0]
- name: centre_post
  shape: cylinder
  radius: 0.04
  length: 0.2
  pose:
    xyz: [0.0, 0.0, 0.2]
    rpy: [0.0, 0.0, 0.0]
