# armada scene: one Panda at a table with objects on it, reaching above and under the table top
# (like the "table pick" and "table under pick" problems of public single-arm benchmarks). Ours,
# for the single-arm planning benchmark.
name: panda_table
robots:
- name: panda0
  model: panda_vamp
  base:
    xyz: [0.0, 0.0, 0.0]
    rpy: [0.0, 0.0, 0.0]
obstacles:
- {name: floor, shape: box, size: [2.0, 2.0, 0.1], pose: {xyz: [0.0, 0.0, -0.1], rpy: [0, 0, 0]}}
- {name: table_top, shape: box, size: [0.6, 1.2, 0.04], pose: {xyz: [0.7, 0.0, 0.42], rpy: [0, 0, 0]}}
- {name: leg_0, shape: box, size: [0.04, 0.04, 0.4], pose: {xyz: [0.44, 0.56, 0.2], rpy: [0, 0, 0]}}
- {name: leg_1, shape: box, size: [0.04, 0.04, 0.4], pose: {xyz: [0.44, -0.56, 0.2], rpy: [0, 0, 0]}}
- {name: leg_2, shape: box, size: [0.04, 0.04, 0.4], pose: {xyz: [0.96, 0.56, 0.2], rpy: [0, 0, 0]}}
- {name: leg_3, shape: box, size: [0.04, 0.04, 0.4], pose: {xyz: [0.96, -0.56, 0.2], rpy: [0, 0, 0]}}
- {name: cup, shape: cylinder, radius: 0.04, length: 0.12, pose: {xyz: [0.55, 0.25, 0.5], rpy: [0, 0, 0]}}
- {name: can, shape: cylinder, radius: 0.035, length: 0.14, pose: {xyz: [0.7, -0.2, 0.51], rpy: [0, 0, 0]}}
- {name: box_0, shape: box, size: [0.12, 0.12, 0.16], pose: {xyz: [0.6, 0.0, 0.52], rpy: [0, 0, 0.4]}}
- {name: box_1, shape: box, size: [0.1, 0.2, 0.08], pose: {xyz: [0.8, 0.3, 0.48], rpy: [0, 0, -0.3]}}
- {name: bin_under, shape: box, size: [0.25, 0.3, 0.12], pose: {xyz: [0.75, -0.25, 0.06], rpy: [0, 0, 0]}}
