# armada scene: one Panda before a bookshelf of six compartments, three levels by two columns
# (like the "bookshelf" problems of public single-arm benchmarks). Ours, for the single-arm
# planning benchmark; the named poses put the hand inside the compartments and outside.
name: panda_shelf
robots:
- name: panda0
  model: panda_vamp
  base:
    xyz: [0.0, 0.0, 0.0]
    rpy: [0.0, 0.0, 0.0]
obstacles:
- {name: floor, shape: box, size: [2.0, 2.0, 0.1], pose: {xyz: [0.0, 0.0, -0.1], rpy: [0, 0, 0]}}
- {name: board_0, shape: box, size: [0.32, 0.84, 0.02], pose: {xyz: [0.7, 0.0, 0.15], rpy: [0, 0, 0]}}
- {name: board_1, shape: box, size: [0.32, 0.84, 0.02], pose: {xyz: [0.7, 0.0, 0.5], rpy: [0, 0, 0]}}
- {name: board_2, shape: box, size: [0.32, 0.84, 0.02], pose: {xyz: [0.7, 0.0, 0.85], rpy: [0, 0, 0]}}
- {name: board_3, shape: box, size: [0.32, 0.84, 0.02], pose: {xyz: [0.7, 0.0, 1.2], rpy: [0, 0, 0]}}
- {name: side_left, shape: box, size: [0.32, 0.02, 1.2], pose: {xyz: [0.7, 0.42, 0.6], rpy: [0, 0, 0]}}
- {name: side_right, shape: box, size: [0.32, 0.02, 1.2], pose: {xyz: [0.7, -0.42, 0.6], rpy: [0, 0, 0]}}
- {name: divider, shape: box, size: [0.32, 0.02, 1.05], pose: {xyz: [0.7, 0.0, 0.675], rpy: [0, 0, 0]}}
- {name: back, shape: box, size: [0.02, 0.84, 1.2], pose: {xyz: [0.87, 0.0, 0.6], rpy: [0, 0, 0]}}
- {name: plinth, shape: box, size: [0.32, 0.84, 0.14], pose: {xyz: [0.7, 0.0, 0.07], rpy: [0, 0, 0]}}
