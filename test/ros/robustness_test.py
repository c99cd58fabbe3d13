#!/usr/bin/python3
"""rostest for armada_planner under stress: cancel latency, a scene change honoured by the next
plan, the goal queue's limit, and a burst of 200 mixed requests after which the node is alive,
answers correctly and has not grown (see robustness.test for the nodes)."""
import math
import os
import random
import statistics
import subprocess
import sys
import threading
import time
import traceback
import types
import unittest

import actionlib
import numpy as np
import rospy
import rostest
from actionlib.action_client import CommState
from actionlib_msgs.msg import GoalStatus
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory

from armada.msg import ErrorCodes, PlanAction, PlanActionGoal, ShortcutGoal
from armada.srv import (AddObstacle, CheckState, CheckStateRequest, GetStateMarkers,
                        MoveObstacle, RemoveObstacle)
from armada_test_support import (SINGLE_GOAL, SINGLE_START, Asserts, Planner, Run, box,
                                 code_name, interpolate, load_poses, plan_goal, pose,
                                 positional, state_name, straight_steps, wait_for, walled_off)

PKG = 'armada'
SINGLE = '/robust_single'    # panda_single: the walled-off problem (no plan exists)
WORKERS = '/robust_workers'  # panda_single on two workers
FOUR = '/robust_four'        # panda_four: scene change and burst
MAX_QUEUED = 50              # ~max_queued_goals (default)
POSES = load_poses('panda_four')
READY, UP, FRONT = POSES['ready'], POSES['up'], POSES['front']


def median_max(xs):
    return statistics.median(xs), max(xs)


class RobustnessTest(Asserts, unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.single = Planner(SINGLE)
        cls.workers = Planner(WORKERS)
        cls.four = Planner(FOUR)

    # --- cancel latency -------------------------------------------------------------------
    # A cancel ends a goal well into its work (three feedback messages, 0.1 s apart on the
    # node's clock) long before its 60 s budget: PREEMPTED, with the time and work reported up
    # to the cancel and no more than the budget's. The latencies are printed, not asserted: a
    # loaded machine may take its time to deliver a cancel and its answer.
    BUDGET = 60.0

    def test_preempt_plan_latency(self):
        p = self.single
        latencies = []
        with walled_off(self, p):
            for i in range(5):
                run = Run(p.plan_client, plan_goal(SINGLE_START, SINGLE_GOAL,
                                                   time_budget=self.BUDGET, seed=i + 1))
                seen = p.plan_feedback.wait_count(run, 3)[-1]  # well into planning
                self.assertFalse(run.done.is_set(), 'the unreachable goal ended: ' + run.describe())
                t = time.monotonic()
                run.cancel()
                run.wait(30.0)
                latencies.append(run.t_done - t)
                self.assert_run(run, GoalStatus.PREEMPTED, ErrorCodes.PREEMPTED, 'while planning')
                r = run.result
                self.assertEqual(len(r.trajectory.points), 0)
                self.assertGreaterEqual(r.planning_time, seen.elapsed)
                self.assertGreaterEqual(r.iterations, seen.iterations)
                self.assertLess(r.planning_time, self.BUDGET, 'planned to the end of its budget')
        med, worst = median_max(latencies)
        print('[robustness] Plan cancel -> result: %s s; median %.4f s, max %.4f s'
              % (', '.join('%.4f' % x for x in latencies), med, worst))
        rospy.loginfo('Plan cancel latencies %s: median %.4f s, max %.4f s', latencies, med, worst)

    def test_preempt_shortcut_latency(self):
        p = self.four
        traj = self.plan(p, READY, FRONT).trajectory
        before = traj.points[-1].time_from_start.to_sec()
        latencies = []
        for i in range(3):
            run = Run(p.shortcut_client, ShortcutGoal(trajectory=traj, time_budget=self.BUDGET,
                                                      seed=i + 1))
            wait_for(lambda: run.done.is_set() or len(p.shortcut_feedback.of(run)) >= 3, 30.0,
                     'three feedback messages or the result of shortcut goal %d' % i)
            if run.done.is_set():  # reached the makespan's lower bound: nothing to cancel
                self.assert_run(run, GoalStatus.SUCCEEDED, ErrorCodes.SUCCESS)
                continue
            seen = p.shortcut_feedback.of(run)[-1]
            t = time.monotonic()
            run.cancel()
            run.wait(30.0)
            latencies.append(run.t_done - t)
            self.assert_run(run, GoalStatus.PREEMPTED, ErrorCodes.PREEMPTED)
            r = run.result
            self.assertGreaterEqual(r.shortcut_time, seen.elapsed)
            self.assertLess(r.shortcut_time, self.BUDGET, 'shortcut to the end of its budget')
            # The best trajectory so far comes back with the cancel.
            self.assertGreater(len(r.trajectory.points), 1)
            self.assertAlmostEqual(r.makespan_before, before, delta=1e-6)
            self.assertLessEqual(r.makespan, seen.makespan + 1e-9)
        self.assertTrue(latencies, 'every shortcut ended by itself before its third feedback')
        med, worst = median_max(latencies)
        print('[robustness] Shortcut cancel -> result: %s s; median %.4f s, max %.4f s'
              % (', '.join('%.4f' % x for x in latencies), med, worst))

    # --- the queue's limit ----------------------------------------------------------------
    def test_queue_full(self):
        p = self.single
        ac = actionlib.ActionClient(SINGLE + '/plan', PlanAction)
        self.assertTrue(ac.wait_for_server(rospy.Duration(10.0)))
        goal = plan_goal(SINGLE_START, SINGLE_GOAL, time_budget=60.0)
        with walled_off(self, p):
            running = Run(p.plan_client, goal)
            self.assertTrue(running.wait_running(10.0), running.describe())
            queued = []
            for _ in range(MAX_QUEUED):
                # One at a time: rospy's goal publisher drops messages beyond a queue of 10.
                queued.append(ac.send_goal(goal))
                h = queued[-1]
                self.wait_until(lambda: h.get_comm_state() != CommState.WAITING_FOR_GOAL_ACK,
                                30.0, 'queued goal %d acknowledged' % len(queued))
            extra = ac.send_goal(goal)
            self.wait_until(lambda: extra.get_comm_state() == CommState.DONE, 30.0,
                            'the goal beyond the queue refused')
            self.assertEqual(extra.get_goal_status(), GoalStatus.ABORTED, self.describe(extra))
            res = extra.get_result()
            self.assertIsNotNone(res)
            self.assert_code(res, ErrorCodes.INVALID_REQUEST, 'queue')
            # The node takes goals in order, and answers a refusal at once on the one result
            # topic: a refusal of any of the first ones would have come before this one.
            rejected = [h for h in queued if h.get_comm_state() == CommState.DONE]
            self.assertEqual(rejected, [], '%d of %d queued goals were refused: %s' % (
                len(rejected), MAX_QUEUED,
                rejected and self.describe(rejected[0])))
            self.assertFalse(running.done.is_set(), 'the running goal ended: '
                             + running.describe())
            # Cancel them all: the queued ones leave at once, the running one within 100 ms.
            t = time.monotonic()
            p.plan_client.cancel_all_goals()
            running.wait(30.0)
            self.wait_until(lambda: all(h.get_comm_state() == CommState.DONE for h in queued),
                            30.0, 'queued goals cancelled')
            print('[robustness] queue full: goal %d refused (%s); all cancelled in %.3f s'
                  % (MAX_QUEUED + 2, res.message, time.monotonic() - t))
            self.assert_run(running, GoalStatus.PREEMPTED, ErrorCodes.PREEMPTED)
            for h in queued:
                self.assertIn(h.get_goal_status(), (GoalStatus.PREEMPTED, GoalStatus.RECALLED),
                              self.describe(h))
                self.assert_code(h.get_result(), ErrorCodes.PREEMPTED)

    def test_flood_every_goal_answered(self):
        # 200 goals back to back behind a long one, from a client that drops none
        # (flood_client.py): each is queued or refused ("queue full"), none lost on its way.
        p = self.single
        flood_size = 200
        goal = plan_goal(SINGLE_START, SINGLE_GOAL, time_budget=60.0)
        with walled_off(self, p):
            running = Run(p.plan_client, goal)
            self.assertTrue(running.wait_running(10.0), running.describe())
            try:
                out = subprocess.run(
                    [sys.executable, os.path.join(os.path.dirname(__file__), 'flood_client.py'),
                     SINGLE, str(flood_size)], capture_output=True, text=True, timeout=90)
                self.assertIn('acknowledged=%d refused=%d of %d'
                              % (flood_size, flood_size - MAX_QUEUED, flood_size), out.stdout,
                              out.stdout + out.stderr[-2000:])
                self.assertFalse(running.done.is_set(), running.describe())
            finally:
                p.plan_client.cancel_all_goals()
                running.wait(10.0)

    # --- workers --------------------------------------------------------------------------
    def test_workers_run_another_clients_goal_beside_a_long_one(self):
        # ~workers 2: while this client's long goal runs (60 s budget, no plan exists), a short
        # goal of another client runs on the second worker and is answered first; this client's
        # own next goal waits for its long one (each client's goals run in order).
        p = self.workers
        near = list(SINGLE_START)
        near[6] += 0.3  # the wrist turned: a short straight motion
        with walled_off(self, p):
            self.assertTrue(p.is_free(near), 'the short goal collides with the walls')
            long = Run(p.plan_client, plan_goal(SINGLE_START, SINGLE_GOAL, time_budget=60.0))
            p.plan_feedback.wait_count(long, 2)  # running
            same = Run(p.plan_client, plan_goal(SINGLE_START, near)).wait_acknowledged()
            # Another client: actionlib names a goal CALLER-COUNT-STAMP; the node runs goals of
            # different callers side by side.
            pub = rospy.Publisher(WORKERS + '/plan/goal', PlanActionGoal, queue_size=10)
            wait_for(lambda: pub.get_num_connections() > 0, 30.0, 'a connection to plan/goal')
            other = PlanActionGoal()
            other.header.stamp = other.goal_id.stamp = rospy.Time.now()
            other.goal_id.id = '/another_client-1-%d.0' % other.goal_id.stamp.secs
            other.goal = plan_goal(SINGLE_START, near)
            pub.publish(other)
            answer = p.plan_results.wait_count(types.SimpleNamespace(goal_id=other.goal_id.id), 1,
                                               timeout=60.0)[0]
            self.assertFalse(long.done.is_set(), long.describe())
            self.assertEqual(answer.error_code.val, ErrorCodes.SUCCESS, answer.message)
            self.assertFalse(same.done.is_set(), same.describe())
            self.assertEqual(p.plan_feedback.of(same), [], "the same client's goal started")
            long.cancel()
            long.wait(30.0)
            same.wait(30.0)
            self.assert_run(long, GoalStatus.PREEMPTED, ErrorCodes.PREEMPTED)
            self.assert_run(same, GoalStatus.SUCCEEDED, ErrorCodes.SUCCESS)
            ids = [other.goal_id.id, long.goal_id, same.goal_id]
            self.assertEqual([i for i in p.plan_results.goal_ids() if i in ids], ids)

    def wait_until(self, cond, timeout, what):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if cond():
                return
            time.sleep(0.01)
        self.fail('timed out waiting for: ' + what)

    @staticmethod
    def describe(handle):
        res = handle.get_result()
        return 'status %s, %s' % (state_name(handle.get_goal_status()),
                                  res and '%s: %s' % (code_name(res.error_code.val), res.message))

    # --- scene change ---------------------------------------------------------------------
    def plan(self, p, a, b, **kw):
        kw.setdefault('time_budget', 10.0)
        run = p.run_plan(plan_goal(a, b, **kw), timeout=kw['time_budget'] + 30.0)
        self.assert_run(run, GoalStatus.SUCCEEDED, ErrorCodes.SUCCESS)
        self.assert_trajectory(p, run.result.trajectory, a, b)
        return run.result

    def test_scene_change_honoured(self):
        p = self.four
        a, b = READY, UP
        mid = interpolate(a, b, 0.5)
        steps = straight_steps(p, a, b)
        first = self.plan(p, a, b)
        self.assertEqual(len(first.trajectory.points), steps + 1,
                         'READY -> UP is free in a straight line at full speed: %d steps, got %d '
                         'points' % (steps, len(first.trajectory.points)))
        # A box on one of the arms' spheres at the middle of that line, clear of every sphere
        # at both ends.
        ends = p.spheres(a) + p.spheres(b)
        middle = p.spheres(mid)
        self.assertTrue(ends and middle, 'no spheres in the state markers')

        def clearance(c):
            return min(np.linalg.norm(c - c2) - r2 for c2, r2 in ends)
        placed = None
        for c, r in sorted(middle, key=lambda s: -clearance(s[0]))[:20]:
            side = min(0.15, 1.6 * clearance(c) / math.sqrt(3.0))
            if side < 0.02:
                break
            self.assert_code(p.add_obstacle(obstacle=box('blocker', c, [side] * 3)),
                             ErrorCodes.SUCCESS)
            hit = p.check(mid, all_contacts=True)
            if p.is_free(a) and p.is_free(b) and any(
                    'blocker' in (x.first, x.second) for x in hit.contacts):
                placed = (c, side)
                break
            self.assert_code(p.remove_obstacle(name='blocker'), ErrorCodes.SUCCESS)
        self.assertIsNotNone(placed, 'found no place for a box across the straight line')
        try:
            print('[robustness] blocker: %.3f m box at (%.3f, %.3f, %.3f)'
                  % (placed[1], placed[0][0], placed[0][1], placed[0][2]))
            self.assertFalse(p.is_free(mid))
            second = self.plan(p, a, b)   # every point re-checked with the box in place
            print('[robustness] READY -> UP: %d points straight, %d around the box'
                  % (len(first.trajectory.points), len(second.trajectory.points)))
            self.assertNotEqual(p.ordered(second.trajectory), p.ordered(first.trajectory),
                                'the plan ignored the box')
        finally:
            self.assert_code(p.remove_obstacle(name='blocker'), ErrorCodes.SUCCESS)
        third = self.plan(p, a, b)
        self.assertEqual(len(third.trajectory.points), steps + 1, 'box gone: straight again')

    # --- burst ----------------------------------------------------------------------------
    def test_burst(self):
        p = self.four
        traj = self.plan(p, READY, FRONT).trajectory
        rss = {}
        failures = []
        counter = {'n': 0}
        lock = threading.Lock()

        def worker(tid, n, seed):
            try:
                Burst(p, tid, traj, failures, lock, counter, seed).run(n)
            except Exception:
                with lock:
                    failures.append('thread %d: %s' % (tid, traceback.format_exc()))

        t0 = time.monotonic()
        worker(0, 50, 1)                                         # warm-up, one thread
        rss['warm'] = p.rss_kb()
        warm = counter['n']
        t1 = time.monotonic()
        threads = [threading.Thread(target=worker, args=(tid, 50, 10 + tid))
                   for tid in range(1, 5)]                      # 4 x 50, concurrently
        for t in threads:
            t.start()
        for t in threads:
            t.join(120.0)
        self.assertFalse(any(t.is_alive() for t in threads), 'a burst thread hangs')
        t2 = time.monotonic()
        self.assertTrue(p.alive(), 'the node died in the burst')
        final = self.plan(p, READY, FRONT)
        rss['after'] = p.rss_kb()
        growth = (rss['after'] - rss['warm']) / 1024.0
        print('[robustness] burst: %d warm-up requests in %.1f s, %d more in %.1f s; VmRSS %d kB '
              'after warm-up, %d kB after the burst (%+.1f MB)' % (
                  warm, t1 - t0, counter['n'] - warm, t2 - t1, rss['warm'], rss['after'],
                  growth))
        rospy.loginfo('burst VmRSS: %d kB after warm-up, %d kB after', rss['warm'], rss['after'])
        self.assertEqual(failures, [], '%d wrong answers, first: %s'
                         % (len(failures), failures[:5]))
        self.assertGreaterEqual(counter['n'] - warm, 200)
        self.assertGreater(len(final.trajectory.points), 1)
        self.assertLess(growth, 20.0, 'resident memory grew by %.1f MB' % growth)
        # The burst's obstacles are all gone.
        names = {o.name for o in p.get_scene().obstacles}
        self.assertFalse([n for n in names if n.startswith('burst_')], names)


class Burst:
    """One client thread of the burst: its own action clients and service proxies; wrong
    answers are collected in failures."""

    def __init__(self, p, tid, traj, failures, lock, counter, seed):
        self.p = p
        self.tid = tid
        self.traj = traj
        self.failures = failures
        self.lock = lock
        self.counter = counter
        self.rng = random.Random(seed)
        self.plan_client = p.new_plan_client()
        self.shortcut_client = p.new_shortcut_client()
        node = p.node
        self.check_state = rospy.ServiceProxy(node + '/check_state', CheckState)
        self.markers = rospy.ServiceProxy(node + '/get_state_markers', GetStateMarkers)
        self.add = rospy.ServiceProxy(node + '/add_obstacle', AddObstacle)
        self.move = rospy.ServiceProxy(node + '/move_obstacle', MoveObstacle)
        self.remove = rospy.ServiceProxy(node + '/remove_obstacle', RemoveObstacle)
        self.obstacles = []
        self.k = 0

    def fail(self, what):
        with self.lock:
            self.failures.append('thread %d: %s' % (self.tid, what))

    def count(self):
        with self.lock:
            self.counter['n'] += 1

    def expect(self, what, got, want):
        if got != want:
            self.fail('%s: want %s, got %s' % (what, code_name(want), code_name(got)))

    def run(self, n):
        ops = [self.plan_ok, self.plan_bad, self.shortcut_ok, self.shortcut_bad, self.check_ok,
               self.check_bad, self.scene_update, self.scene_bad, self.cancel, self.markers_ok]
        weights = [3, 3, 2, 1, 3, 2, 3, 1, 2, 1]
        done = 0
        while done < n:
            op = self.rng.choices(ops, weights)[0]
            done += op() or 1
        for name in self.obstacles:             # leave the scene as it was
            self.remove(name=name)
            self.count()

    def act(self, client, goal, timeout=30.0):
        run = Run(client, goal)
        if not run.done.wait(timeout):
            self.fail('no result within %.0f s for %s' % (timeout, type(goal).__name__))
            return None
        return run

    def plan_ok(self):
        goal = self.rng.choice([UP, FRONT])
        run = self.act(self.plan_client, plan_goal(READY, goal, seed=self.rng.randint(1, 99),
                                                   shortcut_time=self.rng.choice([0, 0, 0.05])))
        self.count()
        if run and (run.state != GoalStatus.SUCCEEDED or not run.result.trajectory.points):
            self.fail('plan: ' + run.describe())

    def plan_bad(self):
        nan = math.nan
        cases = [
            (plan_goal('ready', 'no_such_pose'), ErrorCodes.INVALID_ROBOT_OR_JOINT),
            (plan_goal(READY[:27], 'up'), ErrorCodes.INVALID_ROBOT_STATE),
            (plan_goal('ready', [nan] * 28), ErrorCodes.INVALID_ROBOT_STATE),
            (plan_goal('ready', 'up', planner='prm'), ErrorCodes.INVALID_REQUEST),
            (plan_goal('ready', 'up', time_budget=-1.0), ErrorCodes.INVALID_REQUEST),
            (plan_goal('ready', 'up', time_budget=1e9), ErrorCodes.INVALID_REQUEST),
            (plan_goal('ready', 'tiled_clean'), ErrorCodes.GOAL_IN_COLLISION),
            (plan_goal('overlap', 'ready'), ErrorCodes.START_STATE_IN_COLLISION),
            (plan_goal(JointState(name=['nobody/joint1'], position=[0.0]), 'up'),
             ErrorCodes.INVALID_ROBOT_OR_JOINT),
        ]
        goal, code = self.rng.choice(cases)
        run = self.act(self.plan_client, goal)
        self.count()
        if run:
            if run.state != GoalStatus.ABORTED or run.result is None:
                self.fail('bad plan: ' + run.describe())
            else:
                self.expect('bad plan (%s)' % run.result.message, run.result.error_code.val, code)

    def shortcut_ok(self):
        run = self.act(self.shortcut_client,
                       ShortcutGoal(trajectory=self.traj, time_budget=0.05,
                                    method=self.rng.choice(['dts', 'composite', 'rr']),
                                    seed=self.rng.randint(1, 99)))
        self.count()
        if run and run.state != GoalStatus.SUCCEEDED:
            self.fail('shortcut: ' + run.describe())

    def shortcut_bad(self):
        goal = self.rng.choice([ShortcutGoal(trajectory=JointTrajectory()),
                                ShortcutGoal(trajectory=self.traj, method='magic'),
                                ShortcutGoal(trajectory=self.traj, time_budget=math.nan)])
        run = self.act(self.shortcut_client, goal)
        self.count()
        if run:
            if run.state != GoalStatus.ABORTED or run.result is None:
                self.fail('bad shortcut: ' + run.describe())
            else:
                self.expect('bad shortcut', run.result.error_code.val, ErrorCodes.INVALID_REQUEST)

    def check_ok(self):
        res = self.check_state(CheckStateRequest(state=positional(READY),
                                                 all_contacts=self.rng.random() < 0.5))
        self.count()
        if res.error_code.val != ErrorCodes.SUCCESS or not res.valid:
            self.fail('check READY: %s %s' % (code_name(res.error_code.val), res.message))

    def check_bad(self):
        state = self.rng.choice([positional([]), positional([math.nan] * 28),
                                 positional(READY * 2),
                                 JointState(name=['x'] * 28, position=READY)])
        res = self.check_state(CheckStateRequest(state=state))
        self.count()
        if res.error_code.val == ErrorCodes.SUCCESS:
            self.fail('bad check_state answered SUCCESS')

    def markers_ok(self):
        res = self.markers(state=positional(self.rng.choice([READY, UP, FRONT])), ns='burst')
        self.count()
        if res.error_code.val != ErrorCodes.SUCCESS or not res.markers.markers:
            self.fail('markers: %s %s' % (code_name(res.error_code.val), res.message))

    def far(self):
        # Out of every arm's reach: the burst's obstacles never change a plan.
        return (self.rng.uniform(-1, 1), self.rng.uniform(-1, 1), self.rng.uniform(3.0, 4.0))

    def scene_update(self):
        if self.obstacles and self.rng.random() < 0.4:
            name = self.obstacles.pop(self.rng.randrange(len(self.obstacles)))
            self.expect('remove', self.remove(name=name).error_code.val, ErrorCodes.SUCCESS)
        elif self.obstacles and self.rng.random() < 0.5:
            name = self.rng.choice(self.obstacles)
            self.expect('move', self.move(name=name, pose=pose(*self.far())).error_code.val,
                        ErrorCodes.SUCCESS)
        else:
            self.k += 1
            name = 'burst_%d_%d' % (self.tid, self.k)
            res = self.add(obstacle=box(name, self.far(), [self.rng.uniform(0.05, 0.3)] * 3))
            self.expect('add', res.error_code.val, ErrorCodes.SUCCESS)
            self.obstacles.append(name)
        self.count()

    def scene_bad(self):
        case = self.rng.randrange(4)
        if case == 0:
            res = self.add(obstacle=box('table_segment_0', self.far(), [0.1] * 3))
            code = ErrorCodes.INVALID_REQUEST
        elif case == 1:
            res = self.add(obstacle=box('burst_bad', self.far(), [0.1, -1.0, 0.1]))
            code = ErrorCodes.INVALID_REQUEST
        elif case == 2:
            res = self.move(name='ghost_%d' % self.tid, pose=pose(0, 0, 3))
            code = ErrorCodes.INVALID_ROBOT_OR_JOINT
        else:
            res = self.add(obstacle=box('burst_nan', (math.nan, 0, 3), [0.1] * 3))
            code = ErrorCodes.INVALID_REQUEST
        self.count()
        self.expect('bad scene update (%s)' % res.message, res.error_code.val, code)

    def cancel(self):
        run = Run(self.plan_client, plan_goal(READY, FRONT, shortcut_time=0.5,
                                              seed=self.rng.randint(1, 99)))
        time.sleep(self.rng.uniform(0.0, 0.1))
        # Cancel only once the server has acknowledged the goal: rospy's actionlib marks a goal
        # cancelled before that LOST when a status message that predates it arrives.
        deadline = time.monotonic() + 5.0
        while run.comm_state is None and time.monotonic() < deadline:
            time.sleep(0.002)
        run.cancel()
        self.count()
        self.count()
        if not run.done.wait(10.0):
            self.fail('a cancelled goal never ended')
            return 2
        if run.state == GoalStatus.SUCCEEDED:
            return 2
        if run.state not in (GoalStatus.PREEMPTED, GoalStatus.RECALLED) or run.result is None:
            self.fail('cancelled goal: ' + run.describe())
        elif run.result.error_code.val != ErrorCodes.PREEMPTED:
            self.fail('cancelled goal: ' + run.describe())
        return 2  # the goal and its cancel


if __name__ == '__main__':
    rospy.init_node('robustness_test', anonymous=True)
    rostest.rosrun(PKG, 'robustness', RobustnessTest)
