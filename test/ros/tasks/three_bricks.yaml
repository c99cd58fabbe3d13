# armada task for the execution rostest: two bricks side by side in the middle of panda_two's
# table, one from each arm's supply, and a third pressed on top of both. Metres, radians.
name: three_bricks
scene: panda_two
home: ready
gripper: {link: panda_hand, touch: [panda_hand, panda_leftfinger, panda_rightfinger]}
grasp: {xyz: [0, 0, 0.105], rpy: [3.14159265, 0, 0]}
approach: 0.08
retreat: 0.08
parts:
  - {name: b0, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.1200, 0.3000, 0.1150]}}
  - {name: b1, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.1200, -0.3000, 0.1150]}}
  - {name: b2, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.2200, 0.3000, 0.1150]}}
steps:
  - {part: b0, target: {xyz: [-0.0375, 0.0000, 0.1150]}, robot: any}
  - {part: b1, target: {xyz: [0.0375, 0.0000, 0.1150]}, robot: any}
  - {part: b2, target: {xyz: [0.0000, 0.0000, 0.1400]}, robot: any, skill: press}
