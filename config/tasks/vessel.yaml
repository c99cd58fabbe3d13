# armada task: 36 bricks stacked in the middle of panda_two's table, from supply stacks
# on both sides. Written by scripts/make_task.py vessel; metres, radians, world frame.
name: vessel
scene: panda_two
home: ready
gripper: {link: panda_hand, touch: [panda_hand, panda_leftfinger, panda_rightfinger]}
# The brick's centre 10.5 cm along the hand's z (between the fingertips), hand z down.
grasp: {xyz: [0, 0, 0.105], rpy: [3.14159265, 0, 0]}
approach: 0.08
retreat: 0.08
parts:
  - {name: b0, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.1200, 0.3000, 0.1400]}}
  - {name: b1, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.1200, -0.3000, 0.1400]}}
  - {name: b2, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.2200, 0.3000, 0.1400]}}
  - {name: b3, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.2200, -0.3000, 0.1400]}}
  - {name: b4, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.0200, 0.3000, 0.1400]}}
  - {name: b5, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.0200, -0.3000, 0.1400]}}
  - {name: b6, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.0800, 0.3000, 0.1400]}}
  - {name: b7, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.0800, -0.3000, 0.1400]}}
  - {name: b8, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.1200, 0.4300, 0.1150]}}
  - {name: b9, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.1200, -0.4300, 0.1150]}}
  - {name: b10, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.2200, 0.4300, 0.1150]}}
  - {name: b11, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.2200, -0.4300, 0.1150]}}
  - {name: b12, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.0200, 0.4300, 0.1150]}}
  - {name: b13, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.0200, -0.4300, 0.1150]}}
  - {name: b14, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.0800, 0.4300, 0.1150]}}
  - {name: b15, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.0800, -0.4300, 0.1150]}}
  - {name: b16, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.1200, 0.5600, 0.1150]}}
  - {name: b17, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.1200, -0.5600, 0.1150]}}
  - {name: b18, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.2200, 0.5600, 0.1150]}}
  - {name: b19, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.2200, -0.5600, 0.1150]}}
  - {name: b20, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.0200, 0.5600, 0.1150]}}
  - {name: b21, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.0200, -0.5600, 0.1150]}}
  - {name: b22, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.0800, 0.5600, 0.1150]}}
  - {name: b23, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.0800, -0.5600, 0.1150]}}
  - {name: b24, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.2200, 0.6900, 0.1150]}}
  - {name: b25, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.2200, -0.6900, 0.1150]}}
  - {name: b26, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.1200, 0.6900, 0.1150]}}
  - {name: b27, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.1200, -0.6900, 0.1150]}}
  - {name: b28, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.1200, 0.3000, 0.1150]}}
  - {name: b29, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.1200, -0.3000, 0.1150]}}
  - {name: b30, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.2200, 0.3000, 0.1150]}}
  - {name: b31, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.2200, -0.3000, 0.1150]}}
  - {name: b32, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.0200, 0.3000, 0.1150]}}
  - {name: b33, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.0200, -0.3000, 0.1150]}}
  - {name: b34, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [-0.0800, 0.3000, 0.1150]}}
  - {name: b35, shape: box, size: [0.0600, 0.0300, 0.0200], pose: {xyz: [0.0800, -0.3000, 0.1150]}}
steps:
  - {part: b0, target: {xyz: [-0.1500, -0.0600, 0.1150]}, robot: any}
  - {part: b1, target: {xyz: [-0.0750, -0.0600, 0.1150]}, robot: any}
  - {part: b2, target: {xyz: [0.0000, -0.0600, 0.1150]}, robot: any}
  - {part: b3, target: {xyz: [0.0750, -0.0600, 0.1150]}, robot: any}
  - {part: b4, target: {xyz: [0.1500, -0.0600, 0.1150]}, robot: any}
  - {part: b5, target: {xyz: [-0.1500, 0.0600, 0.1150]}, robot: any}
  - {part: b6, target: {xyz: [-0.0750, 0.0600, 0.1150]}, robot: any, skill: press}
  - {part: b7, target: {xyz: [0.0000, 0.0600, 0.1150]}, robot: any}
  - {part: b8, target: {xyz: [0.0750, 0.0600, 0.1150]}, robot: any}
  - {part: b9, target: {xyz: [0.1500, 0.0600, 0.1150]}, robot: any}
  - {part: b10, target: {xyz: [-0.1125, -0.0600, 0.1400]}, robot: any}
  - {part: b11, target: {xyz: [-0.0375, -0.0600, 0.1400]}, robot: any}
  - {part: b12, target: {xyz: [0.0375, -0.0600, 0.1400]}, robot: any}
  - {part: b13, target: {xyz: [0.1125, -0.0600, 0.1400]}, robot: any, skill: press}
  - {part: b14, target: {xyz: [-0.1125, 0.0600, 0.1400]}, robot: any}
  - {part: b15, target: {xyz: [-0.0375, 0.0600, 0.1400]}, robot: any}
  - {part: b16, target: {xyz: [0.0375, 0.0600, 0.1400]}, robot: any}
  - {part: b17, target: {xyz: [0.1125, 0.0600, 0.1400]}, robot: any}
  - {part: b18, target: {xyz: [-0.1500, -0.0600, 0.1650]}, robot: any}
  - {part: b19, target: {xyz: [-0.0750, -0.0600, 0.1650]}, robot: any}
  - {part: b20, target: {xyz: [0.0000, -0.0600, 0.1650]}, robot: any, skill: press}
  - {part: b21, target: {xyz: [0.0750, -0.0600, 0.1650]}, robot: any}
  - {part: b22, target: {xyz: [0.1500, -0.0600, 0.1650]}, robot: any}
  - {part: b23, target: {xyz: [-0.1500, 0.0600, 0.1650]}, robot: any}
  - {part: b24, target: {xyz: [-0.0750, 0.0600, 0.1650]}, robot: any}
  - {part: b25, target: {xyz: [0.0000, 0.0600, 0.1650]}, robot: any}
  - {part: b26, target: {xyz: [0.0750, 0.0600, 0.1650]}, robot: any}
  - {part: b27, target: {xyz: [0.1500, 0.0600, 0.1650]}, robot: any, skill: press}
  - {part: b28, target: {xyz: [-0.1125, -0.0600, 0.1900]}, robot: any}
  - {part: b29, target: {xyz: [-0.0375, -0.0600, 0.1900]}, robot: any}
  - {part: b30, target: {xyz: [0.0375, -0.0600, 0.1900]}, robot: any}
  - {part: b31, target: {xyz: [0.1125, -0.0600, 0.1900]}, robot: any}
  - {part: b32, target: {xyz: [-0.1125, 0.0600, 0.1900]}, robot: any}
  - {part: b33, target: {xyz: [-0.0375, 0.0600, 0.1900]}, robot: any}
  - {part: b34, target: {xyz: [0.0375, 0.0600, 0.1900]}, robot: any, skill: press}
  - {part: b35, target: {xyz: [0.1125, 0.0600, 0.1900]}, robot: any}
