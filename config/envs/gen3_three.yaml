# armada scene (metres, radians; world z up, table top at z = 0.1). Box size = full extents;
# cylinder/capsule axis = local z. Ours: three Kinova Gen3 arms around one round table, as in
# VAMP-MR's real-world demonstration; the bases stand on mounts beside the table, 120 deg apart.
name: gen3_three
robots:
- name: gen3_0
  model: gen3
  base:
    xyz: [0.55, 0.0, 0.1]
    rpy: [0.0, 0.0, 3.141592654]
- name: gen3_1
  model: gen3
  base:
    xyz: [-0.275, 0.476314, 0.1]
    rpy: [0.0, 0.0, -1.047197551]
- name: gen3_2
  model: gen3
  base:
    xyz: [-0.275, -0.476314, 0.1]
    rpy: [0.0, 0.0, 1.047197551]
obstacles:
- name: table
  shape: cylinder
  radius: 0.38
  length: 0.1
  pose:
    xyz: [0.0, 0.0, 0.05]
    rpy: [0.0, 0.0, 0.0]
- name: centre_block
  shape: box
  size: [0.12, 0.12, 0.12]
  pose:
    xyz: [0.0, 0.0, 0.16]
    rpy: [0.0, 0.0, 0.0]
