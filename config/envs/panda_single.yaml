# armada scene: one Panda alone among 10 spheres and 6 boxes, to compare with single-robot
# collision-checking figures (VAMP's Panda benchmarks use ~16 primitive obstacles).
name: panda_single
robots:
- name: panda0
  model: panda_vamp
  base:
    xyz: [0.0, 0.0, 0.0]
    rpy: [0.0, 0.0, 0.0]
obstacles:
- {name: floor, shape: box, size: [2.0, 2.0, 0.1], pose: {xyz: [0.0, 0.0, -0.09], rpy: [0, 0, 0]}}
- {name: shelf_left, shape: box, size: [0.4, 0.05, 0.6], pose: {xyz: [0.5, 0.45, 0.3], rpy: [0, 0, 0]}}
- {name: shelf_right, shape: box, size: [0.4, 0.05, 0.6], pose: {xyz: [0.5, -0.45, 0.3], rpy: [0, 0, 0]}}
- {name: shelf_top, shape: box, size: [0.4, 0.95, 0.05], pose: {xyz: [0.5, 0.0, 0.62], rpy: [0, 0, 0]}}
- {name: wall_back, shape: box, size: [0.05, 1.2, 1.0], pose: {xyz: [-0.6, 0.0, 0.5], rpy: [0, 0, 0.3]}}
- {name: crate, shape: box, size: [0.3, 0.3, 0.2], pose: {xyz: [0.0, 0.6, 0.1], rpy: [0, 0, 0.5]}}
- {name: ball_0, shape: sphere, radius: 0.06, pose: {xyz: [0.45, 0.2, 0.15]}}
- {name: ball_1, shape: sphere, radius: 0.05, pose: {xyz: [0.55, -0.2, 0.2]}}
- {name: ball_2, shape: sphere, radius: 0.08, pose: {xyz: [0.3, 0.0, 0.9]}}
- {name: ball_3, shape: sphere, radius: 0.05, pose: {xyz: [-0.3, 0.4, 0.6]}}
- {name: ball_4, shape: sphere, radius: 0.07, pose: {xyz: [-0.3, -0.4, 0.5]}}
- {name: ball_5, shape: sphere, radius: 0.05, pose: {xyz: [0.0, -0.55, 0.3]}}
- {name: ball_6, shape: sphere, radius: 0.06, pose: {xyz: [0.2, 0.5, 0.8]}}
- {name: ball_7, shape: sphere, radius: 0.05, pose: {xyz: [0.6, 0.0, 0.35]}}
- {name: ball_8, shape: sphere, radius: 0.06, pose: {xyz: [-0.2, 0.0, 1.1]}}
- {name: ball_9, shape: sphere, radius: 0.05, pose: {xyz: [0.1, -0.3, 1.0]}}
