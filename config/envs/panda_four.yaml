# armada scene (metres, radians; world z up, table top at z = 0.1). Box size = full extents;
# cylinder/capsule axis = local z. Attachment pose is in its link's frame. Source: see README (credits).
name: panda_four
robots:
- name: panda0
  model: panda_vamp
  base:
    xyz: [0.4, -0.4, 0.1]
    rpy: [0.0, 0.0, 2.28]
- name: panda1
  model: panda_vamp
  base:
    xyz: [-0.4, -0.4, 0.1]
    rpy: [0.0, 0.0, 0.66]
- name: panda2
  model: panda_vamp
  base:
    xyz: [-0.4, 0.4, 0.1]
    rpy: [0.0, 0.0, -0.66]
- name: panda3
  model: panda_vamp
  base:
    xyz: [0.4, 0.4, 0.1]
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
