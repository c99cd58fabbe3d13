# armada scene (metres, radians; world z up, table top at z = 0.1). Box size = full extents;
# cylinder/capsule axis = local z. Ours: panda_four with the containing Panda sphere model
# (robots/panda) instead of VAMP's; the bases stand on 25 mm mounts, because the containing
# base spheres reach 20 mm below the base, into the table top it stands on.
name: panda_four_contained
robots:
- name: panda0
  model: panda
  base:
    xyz: [0.4, -0.4, 0.125]
    rpy: [0.0, 0.0, 2.28]
- name: panda1
  model: panda
  base:
    xyz: [-0.4, -0.4, 0.125]
    rpy: [0.0, 0.0, 0.66]
- name: panda2
  model: panda
  base:
    xyz: [-0.4, 0.4, 0.125]
    rpy: [0.0, 0.0, -0.66]
- name: panda3
  model: panda
  base:
    xyz: [0.4, 0.4, 0.125]
    rpy: [0.0, 0.0, -2.28]
obstacles:
- name: table_segment_0
  shape: box
  size: [2.0, 0.5, 0.1]
  pose:
    xyz: [0.0, 0.0, 0.05]
    rpy: [0.0, 0.0, 0.0]
- name: table_segment_1
  shape: box
  size: [0.5, 2.0, 0.1]
  pose:
    xyz: [0.0, 0.0, 0.05]
    rpy: [0.0, 0.0, 0.0]
- name: table_segment_2
  shape: box
  size: [0.46, 2.0, 0.1]
  pose:
    xyz: [0.77, 0.0, 0.05]
    rpy: [0.0, 0.0, 0.0]
- name: table_segment_3
  shape: box
  size: [0.46, 2.0, 0.1]
  pose:
    xyz: [-0.77, 0.0, 0.05]
    rpy: [0.0, 0.0, 0.0]
- name: table_segment_4
  shape: box
  size: [2.0, 0.46, 0.1]
  pose:
    xyz: [0.0, 0.77, 0.05]
    rpy: [0.0, 0.0, 0.0]
- name: table_segment_5
  shape: box
  size: [2.0, 0.46, 0.1]
  pose:
    xyz: [0.0, -0.77, 0.05]
    rpy: [0.0, 0.0, 0.0]
