# armada scene (metres, radians; world z up, table top at z = 0.1). Box size = full extents;
# cylinder/capsule axis = local z. Attachment pose is in its link's frame. Source: see README (credits).
name: panda_four_bins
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
- name: bins_box_0_bottom
  shape: box
  size: [0.5, 0.5, 0.02]
  pose:
    xyz: [0.0, 0.0, 0.0]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_0_front
  shape: box
  size: [0.5, 0.02, 0.5]
  pose:
    xyz: [0.0, 0.25, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_0_back
  shape: box
  size: [0.5, 0.02, 0.5]
  pose:
    xyz: [0.0, -0.25, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_0_left
  shape: box
  size: [0.02, 0.5, 0.5]
  pose:
    xyz: [-0.25, 0.0, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_0_right
  shape: box
  size: [0.02, 0.5, 0.5]
  pose:
    xyz: [0.25, 0.0, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_1_bottom
  shape: box
  size: [0.5, 0.5, 0.02]
  pose:
    xyz: [0.5, 0.0, 0.0]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_1_front
  shape: box
  size: [0.5, 0.02, 0.5]
  pose:
    xyz: [0.5, 0.25, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_1_back
  shape: box
  size: [0.5, 0.02, 0.5]
  pose:
    xyz: [0.5, -0.25, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_1_left
  shape: box
  size: [0.02, 0.5, 0.5]
  pose:
    xyz: [0.25, 0.0, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_1_right
  shape: box
  size: [0.02, 0.5, 0.5]
  pose:
    xyz: [0.75, 0.0, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_2_bottom
  shape: box
  size: [0.5, 0.5, 0.02]
  pose:
    xyz: [-0.5, 0.0, 0.0]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_2_front
  shape: box
  size: [0.5, 0.02, 0.5]
  pose:
    xyz: [-0.5, 0.25, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_2_back
  shape: box
  size: [0.5, 0.02, 0.5]
  pose:
    xyz: [-0.5, -0.25, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_2_left
  shape: box
  size: [0.02, 0.5, 0.5]
  pose:
    xyz: [-0.75, 0.0, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_2_right
  shape: box
  size: [0.02, 0.5, 0.5]
  pose:
    xyz: [-0.25, 0.0, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_3_bottom
  shape: box
  size: [0.5, 0.5, 0.02]
  pose:
    xyz: [0.0, 0.5, 0.0]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_3_front
  shape: box
  size: [0.5, 0.02, 0.5]
  pose:
    xyz: [0.0, 0.75, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_3_back
  shape: box
  size: [0.5, 0.02, 0.5]
  pose:
    xyz: [0.0, 0.25, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_3_left
  shape: box
  size: [0.02, 0.5, 0.5]
  pose:
    xyz: [-0.25, 0.5, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_3_right
  shape: box
  size: [0.02, 0.5, 0.5]
  pose:
    xyz: [0.25, 0.5, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_4_bottom
  shape: box
  size: [0.5, 0.5, 0.02]
  pose:
    xyz: [0.0, -0.5, 0.0]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_4_front
  shape: box
  size: [0.5, 0.02, 0.5]
  pose:
    xyz: [0.0, -0.25, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_4_back
  shape: box
  size: [0.5, 0.02, 0.5]
  pose:
    xyz: [0.0, -0.75, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_4_left
  shape: box
  size: [0.02, 0.5, 0.5]
  pose:
    xyz: [-0.25, -0.5, 0.26]
    rpy: [0.0, 0.0, 0.0]
- name: bins_box_4_right
  shape: box
  size: [0.02, 0.5, 0.5]
  pose:
    xyz: [0.25, -0.5, 0.26]
    rpy: [0.0, 0.0, 0.0]
attachments:
- name: panda0_rod
  robot: panda0
  link: panda_link8
  shape: cylinder
  radius: 0.01
  length: 0.3
  pose:
    xyz: [0.0, 0.0, 0.1]
    rpy: [0.0, 1.570796327, 0.0]
  allowed_contacts: [panda_hand, panda_leftfinger, panda_rightfinger]
- name: panda1_rod
  robot: panda1
  link: panda_link8
  shape: cylinder
  radius: 0.01
  length: 0.3
  pose:
    xyz: [0.0, 0.0, 0.1]
    rpy: [0.0, 1.570796327, 0.0]
  allowed_contacts: [panda_hand, panda_leftfinger, panda_rightfinger]
- name: panda2_rod
  robot: panda2
  link: panda_link8
  shape: cylinder
  radius: 0.01
  length: 0.3
  pose:
    xyz: [0.0, 0.0, 0.1]
    rpy: [0.0, 1.570796327, 0.0]
  allowed_contacts: [panda_hand, panda_leftfinger, panda_rightfinger]
- name: panda3_rod
  robot: panda3
  link: panda_link8
  shape: cylinder
  radius: 0.01
  length: 0.3
  pose:
    xyz: [0.0, 0.0, 0.1]
    rpy: [0.0, 1.570796327, 0.0]
  allowed_contacts: [panda_hand, panda_leftfinger, panda_rightfinger]
