#!/usr/bin/python3
"""rostest for armada_planner's BuildTpg action and Plan's build_tpg: a graph of a planned
trajectory (nodes are the trajectory's samples, edges in range, schedule times, makespan, the
latched ~tpg_markers), a trajectory in collision and one with wrong joints refused with their
codes, a goal cancelled while it runs (after its "shortcutting" feedback), and Plan returning the
graph of its trajectory; a node with ~tpg_threads 2 builds the same graph on two checkers.
Feedback and results travel on different topics, so only the cancel test waits for feedback."""
import copy
import threading
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from visualization_msgs.msg import Marker, MarkerArray

from armada.msg import BuildTpgAction, BuildTpgGoal, ErrorCodes
from armada_test_support import Asserts, Planner, Run, plan_goal

PKG = 'armada'
NODE = '/planner_panda_two'
OK = GoalStatus.SUCCEEDED
ABORTED = GoalStatus.ABORTED


class TpgActionTest(Asserts, unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.p = Planner(NODE)
        cls.client = actionlib.ActionClient(NODE + '/build_tpg', BuildTpgAction)
        assert cls.client.wait_for_server(rospy.Duration(30.0)), 'no build_tpg server'
        run = cls.p.run_plan(plan_goal('ready', 'twist_left', time_budget=20.0,
                                       shortcut_time=0.3), timeout=60.0)
        assert run.result.error_code.val == ErrorCodes.SUCCESS, run.describe()
        cls.trajectory = run.result.trajectory
        cls.markers = []
        cls.markers_seen = threading.Event()
        rospy.Subscriber(NODE + '/tpg_markers', MarkerArray, cls.on_markers)

    @classmethod
    def on_markers(cls, msg):
        cls.markers.append(msg)
        cls.markers_seen.set()

    def build(self, trajectory, timeout=120.0, **kw):
        return Run(self.client, BuildTpgGoal(trajectory=trajectory, **kw)).wait(timeout)

    def assert_graph(self, g, trajectory, exact=True):
        """Each robot's nodes are its samples up to its last move (`exact`; after TPG
        shortcutting only its start and end are), schedule times grow by at least dt, edges join
        existing nodes of different robots and never lead into a start."""
        names = trajectory.joint_names
        self.assertEqual(len(g.robots), 2)
        self.assertEqual(g.robot_names, ['panda0', 'panda1'])
        self.assertEqual(len(g.edges) % 4, 0)
        for r, robot in enumerate(g.robots):
            cols = [names.index(j) for j in robot.joint_names]
            self.assertEqual(len(cols), 7)
            samples = [[p.positions[c] for c in cols] for p in trajectory.points]
            nodes = [list(p.positions) for p in robot.points]
            self.assertGreaterEqual(len(nodes), 1)
            # The graph's grid may be finer than the trajectory's (a power of two): every
            # sample it keeps is a node.
            step = int(round(trajectory.points[1].time_from_start.to_sec() / g.dt))
            self.assertIn(step, (1, 2, 4))
            kept = range(0, len(nodes), step) if exact else [0]
            for k in kept:
                for a, b in zip(nodes[k], samples[k // step]):
                    self.assertAlmostEqual(a, b, places=9)
            last = max(i for i, q in enumerate(samples) if i == 0 or q != samples[i - 1])
            for a, b in zip(nodes[-1], samples[last]):
                self.assertAlmostEqual(a, b, places=9)
            times = [p.time_from_start.to_sec() for p in robot.points]
            self.assertEqual(times[0], 0.0)
            for t0, t1 in zip(times, times[1:]):
                self.assertGreaterEqual(t1 - t0, g.dt - 1e-9)
            self.assertLessEqual(times[-1], g.makespan + 1e-9)
        for k in range(0, len(g.edges), 4):
            i, a, j, b = g.edges[k:k + 4]
            self.assertNotEqual(i, j)
            self.assertLess(a, len(g.robots[i].points))
            self.assertLess(b, len(g.robots[j].points))
            self.assertGreater(b, 0)
            # The target waits for the source: its schedule time is at least dt later.
            self.assertGreaterEqual(g.robots[j].points[b].time_from_start.to_sec(),
                                    g.robots[i].points[a].time_from_start.to_sec() + g.dt - 1e-9)
        makespan = trajectory.points[-1].time_from_start.to_sec()
        self.assertGreaterEqual(g.makespan, 0.0)
        self.assertLessEqual(g.makespan, 4 * makespan + 1.0)

    def test_build_a_planned_trajectory(self):
        seen_before = len(self.markers)
        for method in ('transit', 'pointwise'):
            with self.soft(method=method):
                run = self.build(self.trajectory, method=method, shortcut_time=0.2)
                self.assert_run(run, OK, ErrorCodes.SUCCESS)
                r = run.result
                self.assert_graph(r.graph, self.trajectory, exact=False)
                self.assertGreater(r.build_time, 0.0)
                self.assertLessEqual(r.graph.makespan, r.makespan_before_shortcut + 1e-9)
        self.assertTrue(self.markers_seen.wait(10.0), 'no ~tpg_markers')
        # One markers message per build: the last graph's may still be on its way.
        deadline = time.monotonic() + 10.0
        while len(self.markers) < seen_before + 2 and time.monotonic() < deadline:
            time.sleep(0.01)
        last = self.markers[-1].markers
        self.assertEqual(last[0].action, Marker.DELETEALL)
        paths = [m for m in last if m.ns == 'tpg_paths']
        arrows = [m for m in last if m.ns == 'tpg_edges']
        self.assertEqual(len(paths), 2)
        self.assertEqual(len(arrows), len(run.result.graph.edges) // 4)
        for m, robot in zip(paths, run.result.graph.robots):
            self.assertEqual(len(m.points), max(2, len(robot.points)))

    def test_refusals_name_the_cause(self):
        # Both arms at panda_two's 'mirror' pose, which collides, in the middle of the motion.
        poses = __import__('armada_test_support').load_poses('panda_two')
        bad = copy.deepcopy(self.trajectory)
        mid = len(bad.points) // 2
        bad.points[mid].positions = [float(v) for v in poses['mirror']]
        run = self.build(bad)
        self.assert_run(run, ABORTED, ErrorCodes.INVALID_MOTION_PLAN, 'collides', 'sample %d' % mid)
        self.assertEqual(len(run.result.graph.robots), 0)
        wrong = copy.deepcopy(self.trajectory)
        wrong.joint_names[0] = 'panda0/elbow'
        run = self.build(wrong)
        self.assert_run(run, ABORTED, ErrorCodes.INVALID_ROBOT_OR_JOINT, 'panda0/elbow')
        run = self.build(self.trajectory, method='sweep')
        self.assert_run(run, ABORTED, ErrorCodes.INVALID_REQUEST, 'method', 'sweep')
        run = self.build(self.trajectory, group_size=-3)
        self.assert_run(run, ABORTED, ErrorCodes.INVALID_REQUEST, 'group_size')
        run = self.build(self.trajectory, shortcut_time=-1.0)
        self.assert_run(run, ABORTED, ErrorCodes.INVALID_REQUEST, 'shortcut_time')
        # The node is still there and answers.
        run = self.build(self.trajectory)
        self.assert_run(run, OK, ErrorCodes.SUCCESS)
        self.assert_graph(run.result.graph, self.trajectory)

    def test_cancel_while_shortcutting(self):
        run = Run(self.client, BuildTpgGoal(trajectory=self.trajectory, shortcut_time=60.0))
        deadline = rospy.Time.now() + rospy.Duration(30.0)
        while rospy.Time.now() < deadline and not any(
                fb.stage == 'shortcutting' for _, fb in run.feedback):
            rospy.sleep(0.01)
        self.assertTrue(any(fb.stage == 'shortcutting' for _, fb in run.feedback), run.describe())
        run.cancel()
        run.wait(30.0)
        self.assert_run(run, GoalStatus.PREEMPTED, ErrorCodes.PREEMPTED, 'cancelled')
        # What it had is a valid graph.
        self.assert_graph(run.result.graph, self.trajectory, exact=False)
        self.assertLess(run.result.shortcut_time, 30.0)

    def test_tpg_threads_build_the_same_graph(self):
        threaded = actionlib.ActionClient('/planner_tpg_threads/build_tpg', BuildTpgAction)
        self.assertTrue(threaded.wait_for_server(rospy.Duration(30.0)), 'no threaded build_tpg')
        one = self.build(self.trajectory)
        two = Run(threaded, BuildTpgGoal(trajectory=self.trajectory)).wait(120.0)
        self.assert_run(one, OK, ErrorCodes.SUCCESS)
        self.assert_run(two, OK, ErrorCodes.SUCCESS)
        self.assertEqual(one.result.build_threads, 1)
        self.assertEqual(two.result.build_threads, 2)
        self.assertEqual(list(two.result.graph.edges), list(one.result.graph.edges))
        self.assertEqual(two.result.graph.makespan, one.result.graph.makespan)

    def test_plan_with_build_tpg(self):
        goal = plan_goal('ready', 'coop_up', time_budget=20.0, shortcut_time=0.2)
        goal.build_tpg = True
        run = self.p.run_plan(goal, timeout=90.0)
        self.assert_run(run, OK, ErrorCodes.SUCCESS)
        self.assert_graph(run.result.tpg, run.result.trajectory)
        self.assertGreater(run.result.tpg_build_time, 0.0)
        # Without it, no graph.
        run = self.p.run_plan(plan_goal('ready', 'coop_up', time_budget=20.0), timeout=60.0)
        self.assert_run(run, OK, ErrorCodes.SUCCESS)
        self.assertEqual(len(run.result.tpg.robots), 0)


if __name__ == '__main__':
    rospy.init_node('tpg_action_test')
    rostest.rosrun(PKG, 'tpg_action', TpgActionTest)
