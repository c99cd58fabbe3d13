# armada scene (metres, radians; world z up, table top at z = 0.1). Box size = full extents;
# cylinder/capsule axis = local z. Ours: eight Pandas (VAMP's sphere model), four along each long
# side of a 1.6 m x 0.8 m table, 0.4 m apart, facing across; the bases stand on mounts beside it.
name: panda_eight
robots:
- name: panda0
  model: panda_vamp
  base:
    xyz: [-0.6, -0.5, 0.1]
    rpy: [0.0, 0.0, 1.570796327]
- name: panda1
  model: panda_vamp
  base:
    xyz: [-0.2, -0.5, 0.1]
    rpy: [0.0, 0.0, 1.570796327]
- name: panda2
  model: panda_vamp
  base:
    xyz: [0.2, -0.5, 0.1]
    rpy: [0.0, 0.0, 1.570796327]
- name: panda3
  model: panda_vamp
  base:
    xyz: [0.6, -0.5, 0.1]
    rpy: [0.0, 0.0, 1.570796327]
- name: panda4
  model: panda_vamp
  base:
    xyz: [-0.6, 0.5, 0.1]
    rpy: [0.0, 0.0, -1.570796327]
- name: panda5
  model: panda_vamp
  base:
    xyz: [-0.2, 0.5, 0.1]
    rpy: [0.0, 0.0, -1.570796327]
- name: panda6
  model: panda_vamp
  base:
    xyz: [0.2, 0.5, 0.1]
    rpy: [0.0, 0.0, -1.570796327]
- name: panda7
  model: panda_vamp
  base:
    xyz: [0.6, 0.5, 0.1]
    rpy: [0.0, 0.0, -1.570796327]
obstacles:
- name: table
  shape: box
  size: [1.6, 0.8, 0.1]
  pose:
    xyz: [0.0, 0.0, 0.05]
    rpy: [0.0, 0.0, 0.0]
- name: divider
  shape: box
  size: [1.2, 0.04, 0.12]
  pose:
    xyz: [0.0, 0.0, 0.16]
    rpy: [0.0, 0.0, 0.0]
