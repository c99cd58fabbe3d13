# armada scene: one Panda reaching into a cage, a box open only on the side facing the robot
# (like the "cage" problems of public single-arm benchmarks). Ours, for the single-arm planning
# benchmark; the named poses put the hand deep inside, at its mouth, and outside.
name: panda_cage
robots:
- name: panda0
  model: panda_vamp
  base:
    xyz: [0.0, 0.0, 0.0]
    rpy: [0.0, 0.0, 0.0]
obstacles:
- {name: floor, shape: box, size: [2.0, 2.0, 0.1], pose: {xyz: [0.0, 0.0, -0.1], rpy: [0, 0, 0]}}
- {name: stand, shape: box, size: [0.36, 0.44, 0.18], pose: {xyz: [0.6, 0.0, 0.09], rpy: [0, 0, 0]}}
- {name: cage_bottom, shape: box, size: [0.38, 0.48, 0.02], pose: {xyz: [0.6, 0.0, 0.19], rpy: [0, 0, 0]}}
- {name: cage_top, shape: box, size: [0.38, 0.48, 0.02], pose: {xyz: [0.6, 0.0, 0.57], rpy: [0, 0, 0]}}
- {name: cage_left, shape: box, size: [0.38, 0.02, 0.4], pose: {xyz: [0.6, 0.23, 0.38], rpy: [0, 0, 0]}}
- {name: cage_right, shape: box, size: [0.38, 0.02, 0.4], pose: {xyz: [0.6, -0.23, 0.38], rpy: [0, 0, 0]}}
- {name: cage_back, shape: box, size: [0.02, 0.48, 0.4], pose: {xyz: [0.8, 0.0, 0.38], rpy: [0, 0, 0]}}
- {name: post_left, shape: cylinder, radius: 0.02, length: 0.6, pose: {xyz: [0.2, 0.45, 0.3], rpy: [0, 0, 0]}}
- {name: post_right, shape: cylinder, radius: 0.02, length: 0.6, pose: {xyz: [0.2, -0.45, 0.3], rpy: [0, 0, 0]}}
