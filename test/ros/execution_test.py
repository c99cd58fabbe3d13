#!/usr/bin/python3
"""rostest of planning and execution end to end on ROS simulated time (launch/execution.launch
with sim_time, faster than real time): a simulated controller paces a goal marked as a skill by
its skill factor; armada_planner plans from the arms' current states
(start_from_current) with build_tpg, armada_executor runs the graph on two armada_sim_controllers
under seeded delays, and the chain goes on from where the arms stopped. Bad graphs are refused
with their codes; a cancel, a controller fault and a contact each stop every arm; the arms show in
TF through their robot_state_publishers. An assembly task planned by ~plan_task runs on the
executor with its parts (attached and released at their nodes, shown in the markers) and leaves
every part at its target. Tests run in name order: the last leaves the arms in contact."""
import collections
import copy
import os
import threading
import time
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
import yaml
from actionlib_msgs.msg import GoalStatus
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint
from visualization_msgs.msg import MarkerArray

from armada.msg import (ErrorCodes, ExecuteTpgAction, ExecuteTpgGoal,
                        FollowJointTrajectoryAction, FollowJointTrajectoryGoal,
                        FollowJointTrajectoryResult, PlanAction, PlanGoal, PlanTaskAction,
                        PlanTaskGoal, TemporalPlanGraph)
from armada.srv import SetDelays
from armada_test_support import Asserts, Run, load_poses, wait_for

PLANNER = '/armada_planner'
EXECUTOR = '/armada_executor'
ARMS = ['panda0', 'panda1']
OK = GoalStatus.SUCCEEDED
ABORTED = GoalStatus.ABORTED
PREEMPTED = GoalStatus.PREEMPTED
MIDDLE = [0, 0.4, 0, -2.2, 0, 1.5, 0]
TASK = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'tasks', 'three_bricks.yaml')


class ExecutionTest(Asserts, unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.poses = load_poses('panda_two')
        cls.plan_client = actionlib.ActionClient(PLANNER + '/plan', PlanAction)
        cls.exec_client = actionlib.ActionClient(EXECUTOR + '/execute', ExecuteTpgAction)
        assert cls.plan_client.wait_for_server(rospy.Duration(60.0)), 'no plan server'
        assert cls.exec_client.wait_for_server(rospy.Duration(60.0)), 'no execute server'
        cls.lock = threading.Lock()
        cls.states = {}
        # Per arm, its latest joint_states (50 s of ticks) as (stamp, positions).
        cls.history = {arm: collections.deque(maxlen=5000) for arm in ARMS}
        cls.markers = []
        for arm in ARMS:
            rospy.Subscriber('/%s/joint_states' % arm, JointState, cls.on_state, arm)
        rospy.Subscriber(EXECUTOR + '/execution_markers', MarkerArray, cls.markers.append)
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and len(cls.states) < len(ARMS):
            time.sleep(0.05)
        assert len(cls.states) == len(ARMS), 'no joint_states from the controllers'

    @classmethod
    def on_state(cls, msg, arm):
        with cls.lock:
            cls.states[arm] = list(msg.position)
            cls.history[arm].append((msg.header.stamp, tuple(msg.position)))

    def current(self):
        with self.lock:
            return [v for arm in ARMS for v in self.states[arm]]

    def plan_from_current(self, goal_pose, shortcut_time=0.3):
        g = PlanGoal(start_from_current=True, goal_pose=goal_pose, planner='rrt',
                     time_budget=20.0, seed=1, shortcut_time=shortcut_time, build_tpg=True)
        run = Run(self.plan_client, g).wait(120.0)
        self.assert_run(run, OK, ErrorCodes.SUCCESS)
        return run.result

    def execute(self, graph, timeout=120.0, **kw):
        return Run(self.exec_client, ExecuteTpgGoal(graph=graph, **kw)).wait(timeout)

    def assert_at(self, q, want, tol=2e-3):
        self.assertEqual(len(q), len(want))
        for a, b in zip(q, want):
            self.assertAlmostEqual(a, b, delta=tol)

    def wait_at(self, want, tol=2e-3, timeout=60.0):
        """Until the arms' joint_states show them at `want` (the last ones are on their way when
        the executor answers), then the check itself."""
        def there():
            q = self.current()
            return len(q) == len(want) and all(abs(a - b) <= tol for a, b in zip(q, want))
        try:
            wait_for(there, timeout, 'the arms at %s' % want)
        except AssertionError:
            pass  # the check below says where they are
        self.assert_at(self.current(), want, tol)

    def assert_still(self, run, settle=100, ticks=30):
        """Nothing moves any more once the stop has gone through: of each arm's joint_states
        stamped after the node answered `run` (a tick of its controller each, counted by their
        stamps, so how late they reach us does not matter), the `ticks` after the first `settle`
        are all the same. (How soon an arm stops is the core's test: within the 0.02 s tracking
        lag. Here the executor's cancel to the controllers takes its time on a loaded machine:
        `settle` ticks, 1 s of ROS time.)"""
        after = run.result_stamp
        self.assertIsNotNone(after, 'no answer')

        def window(arm):
            with self.lock:
                return [q for t, q in self.history[arm] if t > after][settle:settle + ticks]
        wait_for(lambda: all(len(window(arm)) == ticks for arm in ARMS), 120.0,
                 '%d joint_states of each arm after the answer' % (settle + ticks))
        for arm in ARMS:
            w = window(arm)
            self.assertEqual(w, [w[0]] * ticks, '%s still moves after it was stopped' % arm)

    def test_1_refuses_bad_graphs(self):
        graph = self.plan_from_current('twist_left').tpg
        self.assertGreater(len(graph.edges), 0)
        renamed = copy.deepcopy(graph)
        renamed.robot_names[1] = 'panda9'
        self.assert_run(self.execute(renamed), ABORTED, ErrorCodes.INVALID_ROBOT_OR_JOINT,
                        'robot_names')
        cyclic = copy.deepcopy(graph)
        cyclic.edges = [0, 2, 1, 1, 1, 2, 0, 1]
        self.assert_run(self.execute(cyclic), ABORTED, ErrorCodes.INVALID_REQUEST, 'cycle')
        short = copy.deepcopy(graph)
        short.robots[0].joint_names.pop()
        self.assert_run(self.execute(short), ABORTED, ErrorCodes.INVALID_ROBOT_OR_JOINT,
                        'joint_names')
        elsewhere = copy.deepcopy(graph)
        for p in elsewhere.robots[1].points:
            p.positions = list(self.poses['twist_left'][7:])
        self.assert_run(self.execute(elsewhere), ABORTED, ErrorCodes.INVALID_REQUEST, 'panda1',
                        "from the graph's start")
        self.assert_run(self.execute(graph, delay_seed=1, delays='sluggish'), ABORTED,
                        ErrorCodes.INVALID_REQUEST, 'sluggish')
        endless = copy.deepcopy(graph)
        endless.dt = 10.0
        endless.robots[0].points = endless.robots[0].points[:1] * 400
        endless.edges = []
        run = self.execute(endless)
        self.assert_run(run, ABORTED, ErrorCodes.INVALID_REQUEST, 'an hour')
        self.assert_still(run)  # nothing was sent to the arms

    def test_1_sim_controller_refuses_bad_goals(self):
        client = actionlib.ActionClient('/panda0/follow_joint_trajectory',
                                        FollowJointTrajectoryAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(10.0)))
        here = self.current()[:7]
        names = ['panda_joint%d' % (j + 1) for j in range(7)]

        def goal(names, points):
            return FollowJointTrajectoryGoal(trajectory=JointTrajectory(
                joint_names=names, points=[JointTrajectoryPoint(
                    positions=q, time_from_start=rospy.Duration(t)) for t, q in points]))
        Result = FollowJointTrajectoryResult
        cases = [
            (goal(names[:6], [(0, here[:6])]), Result.INVALID_JOINTS, 'joint_names'),
            (goal(names[:6] + ['elbow'], [(0, here)]), Result.INVALID_JOINTS, 'elbow'),
            (goal(names, [(0, here), (1, here[:3] + [5.0] + here[4:])]), Result.INVALID_GOAL,
             'limits'),
            (goal(names, [(0, here), (2, here), (1, here)]), Result.INVALID_GOAL, 'increase'),
            (goal(names, []), Result.INVALID_GOAL, 'points'),
            (goal(names, [(0, here[:3] + [here[3] - 0.5] + here[4:])]), Result.INVALID_GOAL,
             "from the arm's position"),
        ]
        for g, code, words in cases:
            run = Run(client, g).wait(10.0)
            with self.soft(case=words):
                self.assertEqual(run.state, ABORTED, run.result and run.result.error_string)
                self.assertEqual(run.result.error_code, code, run.result.error_string)
                self.assertIn(words, run.result.error_string)
        res = rospy.ServiceProxy('/panda0/set_delays', SetDelays)(delays='drift=1', seed=1)
        self.assertFalse(res.success)
        self.assertIn('drift', res.message)
        self.assert_still(run)

    def test_1b_sim_controller_paces_skills(self):
        # A goal marked as a skill takes the controller's skill factor (here exactly 3) times its
        # reference time, an unmarked one its own: counted in controller ticks, one feedback a
        # tick while the goal runs.
        client = actionlib.ActionClient('/panda0/follow_joint_trajectory',
                                        FollowJointTrajectoryAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(10.0)))
        delays = rospy.ServiceProxy('/panda0/set_delays', SetDelays)
        res = delays(delays='skill=3:3', seed=1)
        self.assertTrue(res.success, res.message)
        names = ['panda_joint%d' % (j + 1) for j in range(7)]

        def goal(a, b, skill):
            return FollowJointTrajectoryGoal(trajectory=JointTrajectory(
                joint_names=names, points=[
                    JointTrajectoryPoint(positions=a, time_from_start=rospy.Duration(0)),
                    JointTrajectoryPoint(positions=b, time_from_start=rospy.Duration(0.5))]),
                skill=skill)
        try:
            here = self.current()[:7]
            there = here[:6] + [here[6] + 0.1]
            ticks = {}
            for skill, a, b in (('', here, there), ('press', there, here)):
                run = Run(client, goal(a, b, skill)).wait(60.0)
                self.assertEqual(run.state, OK, run.result and run.result.error_string)
                ticks[skill] = len(run.feedback)
            self.assertGreater(ticks[''], 20, ticks)
            self.assertGreater(ticks['press'], 2 * ticks[''], ticks)
            run = Run(client, goal(here, here, 'x' * 101)).wait(10.0)
            self.assertEqual(run.state, ABORTED)
            self.assertEqual(run.result.error_code, FollowJointTrajectoryResult.INVALID_GOAL)
            self.assertIn('skill', run.result.error_string)
        finally:
            res = delays(delays='none', seed=1)
            self.assertTrue(res.success, res.message)

    def test_2_plans_from_current_and_executes_under_delays(self):
        for goal_pose, delays in (('twist_left', 'mild'), ('twist_right', 'heavy')):
            result = self.plan_from_current(goal_pose)
            run = self.execute(result.tpg, delay_seed=7, delays=delays)
            self.assert_run(run, OK, ErrorCodes.SUCCESS)
            r = run.result
            self.assertEqual(list(r.contacts), [])
            self.assertEqual(r.robot_names, ARMS)
            self.assertEqual(len(r.wait_time), 2)
            self.assertAlmostEqual(r.planned_makespan, result.tpg.makespan, places=6)
            self.assertGreater(r.executed_makespan, 0)
            self.wait_at(self.poses[goal_pose])
            # Feedback: each robot's reached node never goes back, and ends at its last node.
            reached = [fb.reached_node for _, fb in run.feedback]
            self.assertGreater(len(reached), 10)
            for a, b in zip(reached, reached[1:]):
                self.assertTrue(all(x <= y for x, y in zip(a, b)), (a, b))
        self.assertTrue(any(m.ns == 'execution_arms' for msg in self.markers for m in msg.markers))

    def test_3_cancel_stops_every_arm(self):
        result = self.plan_from_current('ready')
        run = Run(self.exec_client, ExecuteTpgGoal(graph=result.tpg))
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not run.done.is_set() and not any(
                max(fb.reached_node) >= 3 for _, fb in run.feedback):
            time.sleep(0.005)
        run.cancel()
        run.wait(30.0)
        self.assert_run(run, PREEMPTED, ErrorCodes.PREEMPTED)
        self.assert_still(run)

    def test_4_controller_fault_stops_the_others(self):
        fail = rospy.ServiceProxy('/panda1/set_delays', SetDelays)
        res = fail(delays='fail_after=0.3', seed=1)
        self.assertTrue(res.success, res.message)
        try:
            result = self.plan_from_current('twist_left')
            run = self.execute(result.tpg)  # delay_seed 0: the controllers keep theirs
            self.assert_run(run, ABORTED, ErrorCodes.CONTROL_FAILED, 'panda1', 'simulated fault')
            self.assert_still(run)
        finally:
            res = fail(delays='none', seed=1)
            self.assertTrue(res.success, res.message)

    def test_4b_assembly_task_runs_with_its_parts(self):
        # From the task's home: plan it on the planner node, run its multi-modal graph here.
        self.assert_run(self.execute(self.plan_from_current('ready').tpg), OK, ErrorCodes.SUCCESS)
        self.wait_at(self.poses['ready'], tol=1e-3)
        task_client = actionlib.ActionClient(PLANNER + '/plan_task', PlanTaskAction)
        self.assertTrue(task_client.wait_for_server(rospy.Duration(30.0)))
        planned = Run(task_client, PlanTaskGoal(task=TASK, seed=1, tpg_shortcut_time=0.5))
        planned.wait(120.0)
        self.assert_run(planned, OK, ErrorCodes.SUCCESS)
        graph = planned.result.graph
        self.assertEqual([o.name for o in graph.objects], ['b0', 'b1', 'b2'])
        self.assertEqual(len(graph.changes), 6)
        self.assertEqual(len(graph.skills), 1)
        self.assertGreater(len(graph.touches), 0)
        self.assertLessEqual(planned.result.makespan, planned.result.built_makespan)
        self.assertLess(planned.result.built_makespan, planned.result.synchronous_makespan)
        self.assertIn('tpg_shortcut', [fb.stage for _, fb in planned.feedback])

        run = Run(self.exec_client, ExecuteTpgGoal(modal_graph=graph, delay_seed=3,
                                                   delays='mild')).wait(300.0)
        self.assert_run(run, OK, ErrorCodes.SUCCESS)
        self.assertEqual(list(run.result.contacts), [])
        with open(TASK) as f:
            targets = {s['part']: s['target']['xyz'] for s in yaml.safe_load(f)['steps']}
        self.assertEqual([p.name for p in run.result.parts], ['b0', 'b1', 'b2'])
        for p in run.result.parts:
            at = p.pose.position
            err = sum((a - b) ** 2 for a, b in zip((at.x, at.y, at.z), targets[p.name])) ** 0.5
            self.assertLess(err, 2e-3, '%s ended %.1f mm from its target' % (p.name, err * 1e3))
        self.assertTrue(any(m.ns == 'execution_parts' for msg in self.markers for m in msg.markers))

        # A change naming no part of the graph is refused before anything moves.
        bad = copy.deepcopy(graph)
        bad.changes[0].object = 'b9'
        run = Run(self.exec_client, ExecuteTpgGoal(modal_graph=bad)).wait(30.0)
        self.assert_run(run, ABORTED, ErrorCodes.INVALID_REQUEST, 'graph.changes[0].object', 'b9')
        both = Run(self.exec_client, ExecuteTpgGoal(graph=graph.graph, modal_graph=graph))
        both.wait(30.0)
        self.assert_run(both, ABORTED, ErrorCodes.INVALID_REQUEST, 'not both')

    def test_5_arms_show_in_tf(self):
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        for arm in ARMS:
            self.assertTrue(buf.can_transform('world', arm + '/panda_hand', rospy.Time(0),
                                              rospy.Duration(10.0)), arm)

    def test_6_a_contact_stops_every_arm(self):
        # No edges, both arms straight from where they stand into the middle of the cell: the
        # monitor must stop them.
        here = self.current()
        graph = TemporalPlanGraph(dt=0.1, robot_names=ARMS, makespan=0.1)
        for r, arm in enumerate(ARMS):
            graph.robots.append(JointTrajectory(
                joint_names=['%s/panda_joint%d' % (arm, j + 1) for j in range(7)],
                points=[JointTrajectoryPoint(positions=here[7 * r:7 * r + 7]),
                        JointTrajectoryPoint(positions=MIDDLE,
                                             time_from_start=rospy.Duration(0.1))]))
        run = self.execute(graph)
        self.assert_run(run, ABORTED, ErrorCodes.COLLISION, 'contact')
        self.assertGreater(len(run.result.contacts), 0)
        self.assertEqual(len(run.result.contact_times), len(run.result.contacts))
        self.assert_still(run)

if __name__ == '__main__':
    rospy.init_node('execution_test')
    rostest.rosrun('armada', 'execution', ExecutionTest)
