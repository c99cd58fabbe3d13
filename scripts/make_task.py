#!/usr/bin/python3
"""Writes the shipped assembly tasks (config/tasks/NAME.yaml) for panda_two: bricks stacked
into walls in the middle of the table, fetched from supply stacks on both sides (panda0's at
+y, panda1's at -y). Sized like the paper's tasks: cliff 11, fish 29, vessel 36, chair 258 parts.
fish hands two bricks over: one arm carries them to a transfer spot, the other places them.
Usage: make_task.py NAME [OUT.yaml]."""
import sys

BRICK = (0.06, 0.03, 0.02)      # x, y, z extents: the gripper closes across y
TABLE_TOP = 0.1
GAP = 0.005                      # above the table and between layers (armada's kPartGap: 4 mm)
PITCH = 0.075                    # brick centres along a row: 1.5 cm between bricks
# Walls 12 cm apart across the fingers' span: the Panda model's fingers stand open at +-6.5 cm
# (+-9.2 cm with their spheres), so a neighbour in that direction must be farther.
WALL_SPACING = 0.12


def layer_z(k):
    return TABLE_TOP + GAP + BRICK[2] / 2 + k * (BRICK[2] + GAP)


def wall(y, rows, long_row=5):
    """Rows alternating long_row and long_row - 1 bricks, each on the gaps of the one below."""
    out = []
    for k in range(rows):
        count = long_row if k % 2 == 0 else long_row - 1
        for i in range(count):
            out.append(((i - (count - 1) / 2) * PITCH, y, layer_z(k)))
    return out


def cliff():
    """Rows of 5 and 4, then 2 on the second row's middle bricks."""
    targets = wall(0.0, 2)
    targets += [(x, 0.0, layer_z(2)) for x in (-PITCH / 2, PITCH / 2)]
    return targets


def fish():
    """A body of 3 rows (5, 4, 5) and a tail of rows of 3 and 2 beside it: 29 bricks."""
    targets = wall(-WALL_SPACING / 2, 3) + wall(WALL_SPACING / 2, 3)
    targets += wall(-3 * WALL_SPACING / 2, 2, 3)[:6]
    return targets[:29]


def vessel():
    """Two walls of four rows (5, 4, 5, 4) built up together: 36 bricks."""
    return walls(2, 4, 36)


def walls(count, rows, bricks):
    """`count` parallel walls built up together, a row of each in turn (so that no wall stands
    much taller than the one beside it while the arms work between them)."""
    per_wall = [wall((w - (count - 1) / 2) * WALL_SPACING, rows) for w in range(count)]
    out = []
    for k in range(rows):
        for w in range(count):
            out += [t for t in per_wall[w] if abs(t[2] - layer_z(k)) < 1e-9]
    return out[:bricks]


def chair():
    """Four walls of rows 5, 4, ... built up together: 258 bricks."""
    return walls(4, 15, 258)


def supply_stacks(count):
    """Supply slots alternating between the +y and the -y side, each a stack of bricks; the
    bricks are taken from the top (the loader orders the picks)."""
    slots = {+1: [], -1: []}
    # Rows 13 cm apart (the fingers' span again); the nearest slots first; within an arm's
    # comfortable reach from its base at (+-0.4, 0).
    near = [(x, y) for y in (0.30, 0.43, 0.56) for x in (0.12, 0.22, 0.02, -0.08)]
    for side in (+1, -1):
        for x, y in near + [(0.22, 0.69), (0.12, 0.69)]:
            slots[side].append((side * x, side * y))
    n = len(slots[+1])
    sides = {+1: (count + 1) // 2, -1: count // 2}     # bricks on each side
    out = []
    for i in range(count):
        side = +1 if i % 2 == 0 else -1
        k = i // 2
        # The stacks taken down together, a level at a time from the top, so that none
        # stands much above its neighbours while the arm reaches between them. Slot s holds
        # the bricks k = s, s + n, ..., stacked from the table up, the first taken on top.
        slot = k % n
        in_slot = len(range(slot, sides[side], n))
        x, y = slots[side][slot]
        out.append((x, y, layer_z(in_slot - 1 - k // n)))
    return out


def fmt(v):
    return '[%s]' % ', '.join('%.4f' % x for x in v)


def main():
    name = sys.argv[1]
    targets = {'cliff': cliff, 'fish': fish, 'vessel': vessel, 'chair': chair}[name]()
    sources = supply_stacks(len(targets))
    lines = [
        '# armada task: %d bricks stacked in the middle of panda_two\'s table, from supply stacks'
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
    handovers = {3, 4} if name == 'fish' else set()
    for i, t in enumerate(targets):
        if i in handovers:
            # From panda1's supply to a transfer spot by panda1, then to its target by panda0.
            # Transfer spots on panda0's half of the table, clear of the walls and supplies.
            spot = (0.20, -0.20 if i == 3 else -0.33, layer_z(0))
            lines.append('  - {part: b%d, target: {xyz: %s}, robot: panda1}' % (i, fmt(spot)))
            lines.append('  - {part: b%d, target: {xyz: %s}, robot: panda0}' % (i, fmt(t)))
        else:
            skill = ', skill: press' if name != 'cliff' and i % 7 == 6 else ''
            lines.append('  - {part: b%d, target: {xyz: %s}, robot: any%s}' % (i, fmt(t), skill))
    text = '\n'.join(lines) + '\n'
    if len(sys.argv) > 2:
        with open(sys.argv[2], 'w') as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == '__main__':
    main()
