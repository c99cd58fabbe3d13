# armada scene (metres, radians; world z up, table top at z = 0.1). Box size = full extents;
# cylinder/capsule axis = local z. Attachment pose is in its link's frame. Source: see README (credits).
name: panda_two_rod
robots:
- name: panda0
  model: panda_vamp
  base:
    xyz: [0.4, 0.0, 0.1]
    rpy: [0.0, 0.0, 3.141592654]
- name: panda1
  model: panda_vamp
  base:
    xyz: [-0.4, 0.0, 0.1]
    rpy: [0.0, 0.0, 0.0]
obstacles:
- name: table_segment_0
  shape: box
  size: [0.6, 2.0, 0.1]
  pose:
    xyz: [0.0, 0.0, 0.05]
    rpy: [0.0, 0.0, 0.0]
- name: table_segment_1
  shape: box
  size: [0.5, 2.0, 0.1]
  pose:
    xyz: [0.75, 0.0, 0.05]
    rpy: [0.0, 0.0, 0.0]
- name: table_segment_2
  shape: box
  size: [0.5, 2.0, 0.1]
  pose:
    xyz: [-0.75, 0.0, 0.05]
    rpy: [0.0, 0.0, 0.0]
- name: table_segment_3
  shape: box
  size: [0.2, 0.9, 0.1]
  pose:
    xyz: [0.4, 0.55, 0.05]
    rpy: [0.0, 0.0, 0.0]
- name: table_segment_4
  shape: box
  size: [0.2, 0.9, 0.1]
  pose:
    xyz: [0.4, -0.55, 0.05]
    rpy: [0.0, 0.0, 0.0]
- name: table_segment_5
  shape: box
  size: [0.2, 0.9, 0.1]
  pose:
    xyz: [-0.4, 0.55, 0.05]
    rpy: [0.0, 0.0, 0.0]
- name: table_segment_6
  shape: box
  size: [0.2, 0.9, 0.1]
  pose:
    xyz: [-0.4, -0.55, 0.05]
    rpy: [0.0, 0.0, 0.0]
attachments:
- name: panda0_rod
  robot: panda0
  link: panda_link8
  shape: cylinder
  radius: 0.015
  length: 0.5
  pose:
    xyz: [0.0, 0.0, 0.1]
    rpy: [0.0, 1.570796327, 0.0]
  allowed_contacts: [panda_hand, panda_leftfinger, panda_rightfinger]
- name: panda1_rod
  robot: panda1
  link: panda_link8
  shape: cylinder
  radius: 0.015
  length: 0.5
  pose:
    xyz: [0.0, 0.0, 0.1]
    rpy: [0.0, 1.570796327, 0.0]
  allowed_contacts: [panda_hand, panda_leftfinger, panda_rightfinger]
