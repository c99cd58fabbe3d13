#!/usr/bin/python3
"""Writes a shipped assembly task (config/tasks/NAME.yaml) for panda_two: bricks stacked into a
structure in the middle of the table, fetched from supply areas on both sides (panda0's at +y,
panda1's at -y). Usage: make_task.py NAME [OUT.yaml]. NAME: cliff (11 bricks)."""
import sys

BRICK = (0.06, 0.03, 0.02)      # x, y, z extents: the gripper closes across y
TABLE_TOP = 0.1
GAP = 0.005                      # above the table and between layers (armada's kPartGap: 4 mm)
PITCH = 0.075                    # brick centres along a row: 1.5 cm between bricks


def layer_z(k):
    return TABLE_TOP + GAP + BRICK[2] / 2 + k * (BRICK[2] + GAP)


def cliff():
    """A stepped wall: rows of 5 and 4 bricks, the second on the gaps of the first, and 2 on top
    of the second row's middle bricks."""
    targets = []
    for k, count in enumerate((5, 4, 2)):
        for i in range(count):
            targets.append(((i - (count - 1) / 2) * PITCH, 0.0, layer_z(k)))
    return targets


def supplies(count):
    """Supply slots, alternating between the +y and the -y side, nearest first."""
    slots = {+1: [], -1: []}
    for side in (+1, -1):
        # Rows 13 cm apart across the fingers' span: the Panda model's fingers stand open at
        # +-6.5 cm (+-9.2 cm with their spheres), so a neighbour in that direction must be farther.
        for y in (0.30, 0.43, 0.56):
            for x in (0.12, 0.22, 0.02):
                slots[side].append((side * x, side * y, layer_z(0)))
    out = []
    for i in range(count):
        side = +1 if i % 2 == 0 else -1
        out.append(slots[side][i // 2])
    return out


def fmt(v):
    return '[%s]' % ', '.join('%.4f' % x for x in v)


def main():
    name = sys.argv[1]
    targets = {'cliff': cliff}[name]()
    sources = supplies(len(targets))
    lines = [
        '# armada task: %d bricks stacked in the middle of panda_two\'s table, from supply areas'
        % len(targets),
        '# on both sides. Written by scripts/make_task.py %s; metres, radians, world frame.' % name,
        'name: %s' % name,
        'scene: panda_two',
        'home: ready',
        'gripper: {link: panda_hand, touch: [panda_hand, panda_leftfinger, panda_rightfinger]}',
        '# The brick\'s centre 10.5 cm along the hand\'s z (between the fingertips), hand z down.',
        'grasp: {xyz: [0, 0, 0.105], rpy: [3.14159265, 0, 0]}',
        'approach: 0.08',
        'retreat: 0.08',
        'parts:',
    ]
    for i, s in enumerate(sources):
        lines.append('  - {name: b%d, shape: box, size: %s, pose: {xyz: %s}}'
                     % (i, fmt(BRICK), fmt(s)))
    lines.append('steps:')
    for i, t in enumerate(targets):
        lines.append('  - {part: b%d, target: {xyz: %s}, robot: any}' % (i, fmt(t)))
    text = '\n'.join(lines) + '\n'
    if len(sys.argv) > 2:
        with open(sys.argv[2], 'w') as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == '__main__':
    main()
