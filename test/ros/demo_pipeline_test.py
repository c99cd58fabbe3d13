#!/usr/bin/python3
"""rostest of the demo's pipeline: scripts/demo_client.py's own code (plan from the arms' current
state, DTS, TPG, execute under delays; or with ~task, an assembly task planned by ~plan_task and
executed with its parts), run in-process against planner, executor and simulated controllers,
and the lines it prints."""
import os
import sys
import unittest

import rospkg
import rospy
import rostest

sys.path.insert(0, os.path.join(rospkg.RosPack().get_path('armada'), 'scripts'))
import demo_client  # noqa: E402


class DemoPipelineTest(unittest.TestCase):
    def test_demo_executes_without_contact(self):
        lines = []
        demo_client.out = lines.append
        demo = demo_client.Demo()
        demo.run()
        text = '\n'.join(lines)
        keys = [line.split(':')[0] for line in lines]
        if demo.task:
            self.assertEqual(keys, ['scene', 'task', 'planning time', 'tpg shortcut time',
                                    'makespan one arm at a time', 'tpg makespan', 'delays',
                                    'executed makespan', 'waits', 'collisions',
                                    'parts where planned'], text)
            self.assertTrue(lines[1].startswith('task: ') and '(3 steps: ' in lines[1], text)
            self.assertIn('collisions: 0', lines)
            self.assertTrue(lines[-1].startswith('parts where planned: 3 of 3 '), text)
            one_arm = float(lines[keys.index('makespan one arm at a time')].split()[-2])
            tpg = float(lines[keys.index('tpg makespan')].split()[2])
            self.assertLess(tpg, one_arm, text)
            return
        self.assertEqual(keys, ['scene', 'start -> goal', 'planning time',
                                'makespan before shortcutting', 'makespan after shortcutting',
                                'shortcut time', 'tpg makespan', 'delays', 'executed makespan',
                                'waits', 'collisions'], text)
        self.assertIn('start -> goal: ready -> twist_left', lines)
        self.assertIn('delays: mild (seed 2)', lines)
        self.assertEqual(lines[-1], 'collisions: 0')
        executed = float(lines[keys.index('executed makespan')].split()[2])
        planned = float(lines[keys.index('tpg makespan')].split()[2])
        self.assertGreater(executed, 0.5 * planned, text)
        self.assertTrue(lines[keys.index('waits')].startswith('waits: panda0 '), text)


if __name__ == '__main__':
    rospy.init_node('demo_client')  # the client reads its ~parameters from this name
    rostest.rosrun('armada', 'demo_pipeline', DemoPipelineTest)
