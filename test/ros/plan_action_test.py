#!/usr/bin/python3
"""rostest for armada_planner's Plan and Shortcut actions: one node per shipped scene
(/planner_SCENE, see plan_action.test), success between named poses re-checked through the node's
own ~check_state, shortcutting, the goal queue with two clients, and a request that produces each
error code."""
import copy
import math
import os
import random
import tempfile
import threading
import time
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from genpy import Duration
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

import numpy as np
import actionlib
from armada.msg import (ErrorCodes, LinkPoseGoal, PlanGoal, PlanTaskAction, PlanTaskGoal,
                        ShortcutGoal)
from armada_test_support import (SINGLE_GOAL, SINGLE_START, Asserts, Planner, Run,
                                 interpolate, load_poses, plan_goal, pose, positional,
                                 wait_for, walled_off)

PKG = 'armada'
SCENES = ['panda_two', 'panda_two_rod', 'panda_four', 'panda_four_bins', 'panda_single']
# Two named poses per scene (panda_single ships no pose file: two joint vectors instead).
PROBLEMS = {
    'panda_two': ('ready', 'twist_left'),
    'panda_two_rod': ('ready_pose', 'left_up'),
    'panda_four': ('ready', 'front'),
    # Outside the bins: the bin poses clear the walls by 28 um to 0.3 mm (README, "Between
    # samples"), and certified planning into them rarely succeeds within a test's budget.
    'panda_four_bins': ('ready_pose', 'blue'),
    'panda_single': (SINGLE_START, SINGLE_GOAL),
}
# Named poses in collision, and a free one to pair them with.
IN_COLLISION = {
    'panda_two': ('mirror', 'ready'),
    'panda_two_rod': ('mirror', 'ready_pose'),
    'panda_four': ('tiled_clean', 'ready'),
    'panda_four_bins': ('cross_throw', 'up'),
}
OK = GoalStatus.SUCCEEDED
ABORTED = GoalStatus.ABORTED


class PlanActionTest(Asserts, unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.planners = {s: Planner('/planner_' + s) for s in SCENES}
        cls.poses = {s: load_poses(s) for s in SCENES}

    def resolve(self, scene, value):
        return self.poses[scene][value] if isinstance(value, str) else list(value)

    def plan_ok(self, scene, start, goal, **kw):
        p = self.planners[scene]
        kw.setdefault('time_budget', 20.0)
        run = p.run_plan(plan_goal(start, goal, **kw), timeout=kw['time_budget'] + 30.0)
        self.assert_run(run, OK, ErrorCodes.SUCCESS)
        r = run.result
        self.assert_trajectory(p, r.trajectory, self.resolve(scene, start),
                               self.resolve(scene, goal))
        self.assert_makespan(r.trajectory, r.makespan)
        return run

    # --- success on every scene -----------------------------------------------------------
    def test_scene_is_the_one_asked_for(self):
        for scene in SCENES:
            p = self.planners[scene]
            self.assertEqual(p.scene.name, scene)
            self.assertEqual(sorted(p.scene.pose_names), sorted(self.poses[scene]), scene)

    def test_plan_each_scene(self):
        for scene in SCENES:
            start, goal = PROBLEMS[scene]
            with self.soft(scene=scene):
                run = self.plan_ok(scene, start, goal, time_budget=20.0)
                r = run.result
                n = len(r.trajectory.points)
                answered = run.t_done - run.t_sent
                print('[plan_action] %s: %s -> %s: %d points, makespan %.1f s, planning %.4f s, '
                      '%d iterations, answered in %.3f s' % (
                          scene, start if isinstance(start, str) else 'state',
                          goal if isinstance(goal, str) else 'state', n, r.makespan,
                          r.planning_time, r.iterations, answered))
                self.assertGreaterEqual(n, 2)
                self.assertGreater(r.planning_time, 0.0)
                # Seconds, on the same clock as ours: the planning happened between our goal
                # and its answer.
                self.assertLessEqual(r.planning_time, answered)
                self.assertAlmostEqual(r.makespan_before_shortcut, r.makespan, delta=1e-6,
                                       msg='no shortcutting asked, yet the makespan changed')
                self.assertEqual(r.shortcut_time, 0.0)
                self.assertGreater(r.makespan, 0.0)

    def test_plan_named_states(self):
        """Start and goal as JointStates with every joint named, in a shuffled order."""
        p = self.planners['panda_two']
        a, b = self.poses['panda_two']['ready'], self.poses['panda_two']['twist_left']

        def named(q, seed):
            pairs = list(zip(p.names, q))
            random.Random(seed).shuffle(pairs)
            return JointState(name=[n for n, _ in pairs], position=[v for _, v in pairs])
        run = p.run_plan(plan_goal(named(a, 1), named(b, 2)), timeout=40.0)
        self.assert_run(run, OK, ErrorCodes.SUCCESS)
        self.assert_trajectory(p, run.result.trajectory, a, b)

    def test_plan_cbs(self):
        for scene in SCENES:
            start, goal = PROBLEMS[scene]
            with self.soft(scene=scene):
                run = self.plan_ok(scene, start, goal, planner='cbs', time_budget=60.0)
                print('[plan_action] %s cbs: makespan %.1f s, planning %.3f s, %d CT expansions'
                      % (scene, run.result.makespan, run.result.planning_time,
                         run.result.iterations))

    def test_plan_default_planner_and_budget(self):
        """planner '' and time_budget 0 mean ~default_planner and ~default_time_budget."""
        self.plan_ok('panda_four', 'ready', 'up', planner='', time_budget=0.0)

    def test_plan_deterministic_for_a_seed(self):
        runs = [self.plan_ok('panda_two', 'ready', 'twist_left', seed=7) for _ in range(2)]
        a, b = (self.planners['panda_two'].ordered(r.result.trajectory) for r in runs)
        self.assertEqual(a, b, 'two plans with the same seed differ')

    # --- shortcutting ---------------------------------------------------------------------
    def test_plan_with_shortcut(self):
        scene, start, goal = 'panda_two', 'ready', 'twist_left'
        plain = self.plan_ok(scene, start, goal, seed=3).result
        run = self.plan_ok(scene, start, goal, seed=3, shortcut_time=1.0)
        r = run.result
        print('[plan_action] plan + shortcut: makespan %.1f -> %.1f s (shortcut %.3f s)'
              % (r.makespan_before_shortcut, r.makespan, r.shortcut_time))
        self.assertLessEqual(r.makespan, r.makespan_before_shortcut + 1e-9)
        self.assertAlmostEqual(r.makespan_before_shortcut, plain.makespan, delta=1e-6,
                               msg='same seed, yet the plan before shortcutting differs')
        self.assertGreater(r.shortcut_time, 0.0)
        # Planning, then shortcutting, both between our goal and its answer.
        self.assertLessEqual(r.planning_time + r.shortcut_time, run.t_done - run.t_sent)
        # The feedback in the order the node sent it, up to the one it sends when shortcutting
        # ends (its elapsed is the result's shortcut_time).
        p = self.planners[scene]
        feedback = p.plan_feedback.wait_count(run, 1, cond=lambda fb: (
            fb.stage == 'shortcutting' and fb.elapsed == r.shortcut_time))
        stages = [fb.stage for fb in feedback]
        self.assertEqual(sorted(set(stages)), ['planning', 'shortcutting'], stages)
        self.assertEqual(stages, sorted(stages), 'planning feedback after shortcutting feedback')
        shortcutting = [fb for fb in feedback if fb.stage == 'shortcutting']
        self.assertEqual(shortcutting[-1].elapsed, r.shortcut_time)
        self.assertAlmostEqual(shortcutting[-1].makespan, r.makespan, delta=1e-9)
        for i, fb in enumerate(shortcutting):
            if i + 1 < len(shortcutting):  # sent while running: within the 1 s budget
                self.assertLess(fb.elapsed, 1.0, 'shortcutting went on past its budget')
            if i > 0:
                self.assertGreaterEqual(fb.elapsed, shortcutting[i - 1].elapsed)
                self.assertLessEqual(fb.makespan, shortcutting[i - 1].makespan + 1e-9)
            self.assertLessEqual(fb.makespan, r.makespan_before_shortcut + 1e-9)

    def test_mesh_check(self):
        """mesh_check: the final trajectory re-checked on the links' meshes. A free one reports its
        smallest clearance; one that VAMP's spheres let through but the arm's meshes touch
        (panda_single, pose_00 to pose_05, seed 1: link 6 through a ball) is refused."""
        p = self.planners['panda_two']
        plain = self.plan_ok('panda_two', 'ready', 'twist_left', seed=3).result
        self.assertEqual(plain.mesh_states, 0)
        g = plan_goal('ready', 'twist_left', seed=3)
        g.mesh_check = True
        run = p.run_plan(g, timeout=60.0)
        self.assert_run(run, OK, ErrorCodes.SUCCESS, 'mesh check: min clearance')
        r = run.result
        print('[plan_action] mesh check: %d states, min clearance %.2f mm'
              % (r.mesh_states, r.mesh_clearance * 1e3))
        self.assertGreater(r.mesh_clearance, 0.0)
        self.assertLess(r.mesh_clearance, 1.0)
        self.assertGreaterEqual(r.mesh_states, len(r.trajectory.points))
        self.assertEqual(len(r.trajectory.points), len(plain.trajectory.points))
        g = plan_goal('pose_00', 'pose_05', seed=1)
        g.mesh_check = True
        run = self.planners['panda_single'].run_plan(g, timeout=60.0)
        self.assert_run(run, ABORTED, ErrorCodes.INVALID_MOTION_PLAN, 'mesh check',
                        'panda0/panda_link')
        self.assertEqual(run.result.mesh_clearance, 0.0)
        self.assertEqual(len(run.result.trajectory.points), 0)

    def shortcut_ok(self, p, traj, start, goal, **kw):
        run = p.run_shortcut(ShortcutGoal(trajectory=traj, **kw), timeout=40.0)
        self.assert_run(run, OK, ErrorCodes.SUCCESS)
        r = run.result
        self.assert_trajectory(p, r.trajectory, start, goal)
        self.assert_makespan(r.trajectory, r.makespan)
        self.assertLessEqual(r.makespan, r.makespan_before + 1e-9)
        self.assertAlmostEqual(r.makespan_before,
                               traj.points[-1].time_from_start.to_sec(), delta=1e-6)
        return run

    def test_shortcut_action(self):
        scene = 'panda_two'
        p = self.planners[scene]
        a, b = self.poses[scene]['ready'], self.poses[scene]['twist_left']
        traj = self.plan_ok(scene, 'ready', 'twist_left', seed=5).result.trajectory
        run = self.shortcut_ok(p, traj, a, b, time_budget=1.0, method='dts', seed=2)
        r = run.result
        print('[plan_action] Shortcut dts: makespan %.1f -> %.1f s in %.3f s, %d feedback messages'
              % (r.makespan_before, r.makespan, r.shortcut_time, len(run.feedback)))
        self.assertGreater(len(run.feedback), 0, 'no Shortcut feedback')
        last = math.inf
        for _, fb in run.feedback:
            self.assertGreaterEqual(fb.elapsed, 0.0)
            self.assertLessEqual(fb.makespan, r.makespan_before + 1e-9)
            self.assertLessEqual(fb.makespan, last + 1e-9, 'feedback makespan went up')
            last = fb.makespan
        self.assertLess(r.makespan, r.makespan_before,
                        'a 16 s twist_left plan should be shortened in 1 s')
        for method in ('composite', 'prioritized', 'path', 'rr'):
            with self.soft(method=method):
                self.shortcut_ok(p, traj, a, b, time_budget=0.3, method=method)

    def test_shortcut_any_joint_order(self):
        scene = 'panda_two'
        p = self.planners[scene]
        a, b = self.poses[scene]['ready'], self.poses[scene]['twist_left']
        traj = self.plan_ok(scene, 'ready', 'twist_left', seed=5).result.trajectory
        order = list(range(len(traj.joint_names)))
        random.Random(4).shuffle(order)
        shuffled = JointTrajectory(joint_names=[traj.joint_names[i] for i in order])
        for pt in traj.points:
            shuffled.points.append(JointTrajectoryPoint(
                positions=[pt.positions[i] for i in order], time_from_start=pt.time_from_start))
        self.shortcut_ok(p, shuffled, a, b, time_budget=0.3)

    # --- the queue ------------------------------------------------------------------------
    def test_two_clients_both_succeed(self):
        scene = 'panda_two'
        p = self.planners[scene]
        c1, c2 = p.new_plan_client(), p.new_plan_client()
        # At the same time (two threads released together): both succeed, nobody is
        # preempted.
        runs = {}
        barrier = threading.Barrier(2)

        def send(key, client, goal):
            barrier.wait()
            runs[key] = Run(client, goal)
        threads = [threading.Thread(target=send, args=(
                       'twist_left', c1, plan_goal('ready', 'twist_left', shortcut_time=0.5))),
                   threading.Thread(target=send, args=(
                       'mirror_down', c2, plan_goal('ready', 'mirror_down', shortcut_time=0.5)))]
        for t in threads:
            t.start()
        for t in threads:
            t.join(10.0)
        for goal, run in runs.items():
            run.wait(60.0)
            self.assert_run(run, OK, ErrorCodes.SUCCESS)
            self.assert_trajectory(p, run.result.trajectory, self.poses[scene]['ready'],
                                   self.poses[scene][goal])
        self.assertEqual(len(runs), 2)
        # One after the other: first in, first out. The second client's short goal, sent once
        # the first one runs (its first feedback), waits for it: the node answers the first
        # before the second, and no feedback of the first comes after one of the second.
        r1 = Run(c1, plan_goal('ready', 'twist_left', shortcut_time=1.0))
        self.assertTrue(r1.wait_running(30.0), r1.describe())
        r2 = Run(c2, plan_goal('ready', 'mirror_down', shortcut_time=0.1))
        r1.wait(60.0)
        r2.wait(60.0)
        self.assert_run(r1, OK, ErrorCodes.SUCCESS)
        self.assert_run(r2, OK, ErrorCodes.SUCCESS)
        print('[plan_action] FIFO: first goal done after %.3f s, second after %.3f s'
              % (r1.t_done - r1.t_sent, r2.t_done - r1.t_sent))
        wait_for(lambda: r2.goal_id in p.plan_results.goal_ids(), 30.0, 'the second result')
        order = [g for g in p.plan_results.goal_ids() if g in (r1.goal_id, r2.goal_id)]
        self.assertEqual(order, [r1.goal_id, r2.goal_id], 'the later goal finished first: not FIFO')
        p.plan_feedback.wait_count(r2, 1)
        senders = [g for g in p.plan_feedback.goal_ids() if g in (r1.goal_id, r2.goal_id)]
        self.assertEqual(senders, sorted(senders, key=[r1.goal_id, r2.goal_id].index),
                         'the two goals ran side by side')
        self.assertGreaterEqual(r1.result.shortcut_time, 1.0,
                                'the first goal was cut short by the second')
        # A Shortcut goal from a third client waits in the same queue and also succeeds.
        traj = r1.result.trajectory
        r3 = Run(p.new_plan_client(), plan_goal('ready', 'twist_left', shortcut_time=0.5))
        r4 = Run(p.new_shortcut_client(), ShortcutGoal(trajectory=traj, time_budget=0.2))
        r3.wait(60.0)
        r4.wait(60.0)
        self.assert_run(r3, OK, ErrorCodes.SUCCESS)
        self.assert_run(r4, OK, ErrorCodes.SUCCESS)

    # --- each error code ------------------------------------------------------------------
    def test_error_timed_out(self):
        p = self.planners['panda_single']
        with walled_off(self, p):
            run = p.run_plan(plan_goal(SINGLE_START, SINGLE_GOAL, time_budget=1.0), timeout=60.0)
            wall = run.t_done - run.t_sent
            self.assert_run(run, ABORTED, ErrorCodes.TIMED_OUT)
            r = run.result
            # Feedback every 0.1 s from the first check of the clock (at once): at least one.
            feedback = p.plan_feedback.wait_count(run, 1)
            print('[plan_action] TIMED_OUT after %.3f s (planning_time %.3f s, %d iterations, '
                  '%d feedback): %s' % (wall, r.planning_time, r.iterations, len(feedback),
                                        r.message))
            self.assertGreaterEqual(r.planning_time, 1.0)
            self.assertLessEqual(r.planning_time, wall)
            self.assertEqual(len(r.trajectory.points), 0)
            self.assertGreater(r.iterations, 0)
            for i, fb in enumerate(feedback):
                self.assertEqual(fb.stage, 'planning')
                self.assertLessEqual(fb.elapsed, r.planning_time)
                self.assertLessEqual(fb.iterations, r.iterations)
                if i > 0:
                    self.assertGreaterEqual(fb.elapsed - feedback[i - 1].elapsed, 0.1 - 1e-9,
                                            'feedback more often than every 0.1 s')
                    self.assertGreater(fb.iterations, feedback[i - 1].iterations)
                # Planning ends at its first check of the clock past the budget: only the last
                # feedback may be past it.
                if i + 1 < len(feedback):
                    self.assertLessEqual(fb.elapsed, 1.0, 'planning went on past its budget')
        # Walls gone: the same problem plans (the scene change is seen by the next request).
        self.plan_ok('panda_single', SINGLE_START, SINGLE_GOAL, time_budget=10.0)

    def test_error_preempted(self):
        p = self.planners['panda_single']
        with walled_off(self, p):
            # A running goal: the cancel, not its budget, ends it (how soon is printed, and the
            # wait bounds it only against a hang).
            budget = 60.0
            run = Run(p.plan_client, plan_goal(SINGLE_START, SINGLE_GOAL, time_budget=budget))
            self.assertTrue(run.wait_running(30.0), 'no feedback from a running goal')
            seen = p.plan_feedback.wait_count(run, 1)[-1]
            t = time.monotonic()
            run.cancel()
            run.wait(30.0)
            print('[plan_action] cancel of a running goal answered in %.3f s'
                  % (run.t_done - t))
            self.assert_run(run, GoalStatus.PREEMPTED, ErrorCodes.PREEMPTED, 'while planning')
            self.assertGreaterEqual(run.result.planning_time, seen.elapsed)
            self.assertGreaterEqual(run.result.iterations, seen.iterations)
            self.assertLess(run.result.planning_time, budget, 'planned to the end of its budget')
            # A queued goal: cancelled in the queue, while the goal ahead of it keeps running.
            c1, c2 = p.new_plan_client(), p.new_plan_client()
            first = Run(c1, plan_goal(SINGLE_START, SINGLE_GOAL, time_budget=budget))
            self.assertTrue(first.wait_running(30.0))
            queued = Run(c2, plan_goal(SINGLE_START, SINGLE_GOAL, time_budget=budget))
            queued.wait_acknowledged()
            # The first goal goes on: two more feedback messages after the second was queued.
            n = len(p.plan_feedback.of(first))
            p.plan_feedback.wait_count(first, n + 2)
            self.assertFalse(queued.done.is_set(), 'the queued goal ended before its cancel: '
                             + queued.describe())
            self.assertEqual(p.plan_feedback.of(queued), [], 'a second goal runs beside the first')
            t = time.monotonic()
            queued.cancel()
            queued.wait(30.0)
            print('[plan_action] cancel of a queued goal answered in %.3f s'
                  % (queued.t_done - t))
            self.assertIn(queued.state, (GoalStatus.PREEMPTED, GoalStatus.RECALLED),
                          queued.describe())
            self.assertIsNotNone(queued.result, queued.describe())
            self.assert_code(queued.result, ErrorCodes.PREEMPTED, 'waiting in the queue')
            self.assertFalse(first.done.is_set(), 'cancelling a queued goal ended the running '
                             'one: ' + first.describe())
            first.cancel()
            first.wait(30.0)
            self.assert_run(first, GoalStatus.PREEMPTED, ErrorCodes.PREEMPTED)
            self.assertEqual(p.plan_feedback.of(queued), [], 'the cancelled goal ran')

    def test_running_goal_keeps_its_scene(self):
        """Walls removed while a goal plans: that goal still sees them (it times out); the
        next one does not (it succeeds)."""
        p = self.planners['panda_single']
        with walled_off(self, p) as walls:
            run = Run(p.plan_client, plan_goal(SINGLE_START, SINGLE_GOAL, time_budget=1.5))
            self.assertTrue(run.wait_running(10.0), run.describe())
            walls.remove()
            self.assertTrue(p.is_free(interpolate(SINGLE_START, SINGLE_GOAL, 0.5)))
            run.wait(10.0)
            self.assert_run(run, ABORTED, ErrorCodes.TIMED_OUT)
        self.plan_ok('panda_single', SINGLE_START, SINGLE_GOAL, time_budget=10.0)

    def test_error_start_in_collision(self):
        for scene, (bad, free) in IN_COLLISION.items():
            with self.soft(scene=scene):
                p = self.planners[scene]
                run = self.assert_refused(p, plan_goal(bad, free),
                                          ErrorCodes.START_STATE_IN_COLLISION, 'start')
                if run:
                    self.assert_names_contact(p, self.poses[scene][bad], run.result.message)

    def test_error_goal_in_collision(self):
        for scene, (bad, free) in IN_COLLISION.items():
            with self.soft(scene=scene):
                p = self.planners[scene]
                run = self.assert_refused(p, plan_goal(free, bad),
                                          ErrorCodes.GOAL_IN_COLLISION, 'goal')
                if run:
                    self.assert_names_contact(p, self.poses[scene][bad], run.result.message)

    def test_error_invalid_robot_or_joint(self):
        p = self.planners['panda_two']
        ready = self.poses['panda_two']['ready']
        code = ErrorCodes.INVALID_ROBOT_OR_JOINT
        self.assert_refused(p, plan_goal('ready', 'no_such_pose'), code, 'goal_pose',
                            'no_such_pose')
        self.assert_refused(p, plan_goal('nowhere', 'ready'), code, 'start_pose', 'nowhere')
        for i, bad in ((0, 'nobody/joint1'), (9, 'panda1/panda_joint9'), (3, 'panda_joint4')):
            names = list(p.names)
            names[i] = bad
            state = JointState(name=names, position=list(ready))
            self.assert_refused(p, plan_goal(state, 'twist_left'), code, bad)
            self.assert_refused(p, plan_goal('twist_left', state), code, bad)

    def test_error_invalid_request_plan(self):
        p = self.planners['panda_two']
        code = ErrorCodes.INVALID_REQUEST
        self.assert_refused(p, plan_goal('ready', 'twist_left', planner='prm'), code, 'planner')
        # A start given both as a pose name and as a state is ambiguous.
        both = plan_goal('ready', 'twist_left')
        both.start = positional([0.0] * 14)
        self.assert_refused(p, both, code, 'start_pose')
        for bad in (-1.0, math.nan, math.inf, 1e6, 301.0):
            with self.soft(time_budget=bad):
                self.assert_refused(p, plan_goal('ready', 'twist_left', time_budget=bad), code,
                                    'time_budget')
            with self.soft(shortcut_time=bad):
                self.assert_refused(p, plan_goal('ready', 'twist_left', shortcut_time=bad), code,
                                    'shortcut_time')

    def test_error_invalid_request_shortcut(self):
        scene = 'panda_two'
        p = self.planners[scene]
        code = ErrorCodes.INVALID_REQUEST
        traj = self.plan_ok(scene, 'ready', 'twist_left').result.trajectory
        self.assert_refused(p, ShortcutGoal(trajectory=JointTrajectory()), code, 'trajectory',
                            action='shortcut')
        self.assert_refused(p, ShortcutGoal(trajectory=traj, method='magic'), code, 'method',
                            action='shortcut')
        for bad in (-1.0, math.nan, 1e6):
            with self.soft(time_budget=bad):
                self.assert_refused(p, ShortcutGoal(trajectory=traj, time_budget=bad), code,
                                    'time_budget', action='shortcut')
        # Timing off the 0.1 s grid.
        off = copy.deepcopy(traj)
        off.points[1].time_from_start = Duration.from_sec(0.15)
        run = self.assert_refused(p, ShortcutGoal(trajectory=off), code, action='shortcut')
        if run:
            self.assert_names_any(run.result.message, ['time_from_start', 'trajectory'])
        # All times 0, or falling: the first point that breaks the rule is named.
        still = copy.deepcopy(traj)
        for pt in still.points:
            pt.time_from_start = Duration.from_sec(0.0)
        self.assert_refused(p, ShortcutGoal(trajectory=still), code, 'points[1].time_from_start',
                            'increase', action='shortcut')
        late = copy.deepcopy(traj)
        late.points[0].time_from_start = Duration.from_sec(0.5)
        self.assert_refused(p, ShortcutGoal(trajectory=late), code, 'points[0].time_from_start',
                            'time 0', action='shortcut')

    def test_error_invalid_shortcut_trajectory(self):
        scene = 'panda_two'
        p = self.planners[scene]
        traj = self.plan_ok(scene, 'ready', 'twist_left').result.trajectory
        bad = copy.deepcopy(traj)
        bad.joint_names[2] = 'nobody/joint1'
        self.assert_refused(p, ShortcutGoal(trajectory=bad), ErrorCodes.INVALID_ROBOT_OR_JOINT,
                            'nobody/joint1', action='shortcut')
        bad = copy.deepcopy(traj)
        bad.points[2].positions = list(bad.points[2].positions)[:-1]
        run = self.assert_refused(p, ShortcutGoal(trajectory=bad), ErrorCodes.INVALID_ROBOT_STATE,
                                  action='shortcut')
        if run:
            self.assert_names_any(run.result.message, ['trajectory', 'points'])
        bad = copy.deepcopy(traj)
        q = list(bad.points[2].positions)
        q[4] = math.nan
        bad.points[2].positions = q
        run = self.assert_refused(p, ShortcutGoal(trajectory=bad), ErrorCodes.INVALID_ROBOT_STATE,
                                  action='shortcut')
        if run:
            self.assert_names_any(run.result.message, ['trajectory', 'points'])
        # panda0's wrist (panda_joint7, limits +-2.9671; 0 all along READY -> twist_left) turned
        # to 3.0 at every point: the motion between points is unchanged, the limits are broken.
        bad = copy.deepcopy(traj)
        k = list(bad.joint_names).index('panda0/panda_joint7')
        for pt in bad.points:
            q = list(pt.positions)
            q[k] = 3.0
            pt.positions = q
        self.assert_refused(p, ShortcutGoal(trajectory=bad), ErrorCodes.INVALID_ROBOT_STATE,
                            'panda0/panda_joint7', action='shortcut')

    def test_error_invalid_robot_state(self):
        p = self.planners['panda_two']
        ready = self.poses['panda_two']['ready']
        code = ErrorCodes.INVALID_ROBOT_STATE
        for q in (ready[:13], ready + [0.0]):
            self.assert_refused(p, plan_goal(positional(q), 'twist_left'), code, 'start')
            self.assert_refused(p, plan_goal('twist_left', positional(q)), code, 'goal')
        for v in (math.nan, math.inf):
            q = list(ready)
            q[9] = v
            self.assert_refused(p, plan_goal(positional(q), 'twist_left'), code, 'start')
            self.assert_refused(p, plan_goal('twist_left', positional(q)), code, 'goal')
        q = list(ready)
        q[3] = 1e308  # printed short (%g), not as 309 digits
        run = self.assert_refused(p, plan_goal(positional(q), 'twist_left'), code, '1e+308')
        if run:
            self.assertLess(len(run.result.message), 200, run.result.message)
        q = list(ready)
        q[3] = 1.0  # panda0/panda_joint4 must be below 0.0873
        self.assert_refused(p, plan_goal(positional(q), 'twist_left'), code, 'start',
                            'panda0/panda_joint4')
        self.assert_refused(p, plan_goal('twist_left', positional(q)), code, 'goal',
                            'panda0/panda_joint4')
        state = JointState(name=list(p.names), position=list(ready))
        state.name[1] = state.name[0]
        self.assert_refused(p, plan_goal(state, 'twist_left'), code, 'start')

    def test_error_start_from_current_without_states(self):
        # No controllers run here: the arms' states are missing, then stale; the error names the
        # arm and its topic.
        p = self.planners['panda_two']
        code = ErrorCodes.INVALID_ROBOT_STATE
        goal = plan_goal('ready', 'twist_left')
        goal.start_pose = ''
        goal.start_from_current = True
        self.assert_refused(p, goal, code, 'start_from_current', 'panda0', '/panda0/joint_states')
        ready = self.poses['panda_two']['ready']
        pubs = [rospy.Publisher('/%s/joint_states' % arm, JointState, queue_size=1, latch=True)
                for arm in ('panda0', 'panda1')]
        for r, pub in enumerate(pubs):
            pub.publish(JointState(name=['panda_joint%d' % (j + 1) for j in range(7)],
                                   position=ready[7 * r:7 * r + 7]))
        # Until the planner has both states: a goal to no pose at all is then refused for its
        # goal, or for stale states, no longer for missing ones.
        probe = copy.deepcopy(goal)
        probe.goal_pose = 'no_such_pose'

        def received():
            run = p.run_plan(probe, timeout=30.0)
            return run.result is not None and 'no joint_states' not in run.result.message
        wait_for(received, 30.0, 'the planner to receive the joint_states')
        # From here the states age (none follows): past ~state_timeout they are stale.
        time.sleep(rospy.get_param(p.node + '/state_timeout', 1.0) + 0.2)
        self.assert_refused(p, goal, code, 'panda0', 'stale')
        both = copy.deepcopy(goal)
        both.start_pose = 'ready'
        self.assert_refused(p, both, ErrorCodes.INVALID_REQUEST, 'start_from_current')

    # --- sub-team planning and link pose goals --------------------------------------------
    def test_sub_team_holds_the_others(self):
        """robots = [panda1]: panda0 stays exactly at its start in every point, with either
        planner, and its part of the named goal is not used."""
        p = self.planners['panda_two']
        start, goal = self.poses['panda_two']['ready'], self.poses['panda_two']['twist_left']
        for planner in ('rrt', 'cbs'):
            with self.soft(planner=planner):
                g = plan_goal('ready', 'twist_left', planner=planner, time_budget=20.0)
                g.robots = ['panda1']
                run = p.run_plan(g, timeout=60.0)
                self.assert_run(run, OK, ErrorCodes.SUCCESS)
                points = p.ordered(run.result.trajectory)
                for i, q in enumerate(points):
                    self.assertEqual(q[:7], start[:7], 'held panda0 moved at point %d' % i)
                np.testing.assert_allclose(points[-1][7:], goal[7:], atol=1e-9)
                self.assertGreater(max(abs(a - b) for a, b in zip(points[0][7:], goal[7:])), 0.1)
        g = plan_goal('ready', 'twist_left')
        g.robots = ['panda1', 'nobody']
        self.assert_refused(p, g, ErrorCodes.INVALID_ROBOT_OR_JOINT, 'robots[1]', 'nobody')
        g.robots = ['panda1', 'panda1']
        self.assert_refused(p, g, ErrorCodes.INVALID_REQUEST, 'robots[1]', 'twice')

    def link_goal(self, robot, xyz, quaternion=None, **kw):
        q = quaternion or (0.0, 0.0, 0.0, 1.0)
        return LinkPoseGoal(robot=robot, link='panda_hand', pose=pose(*xyz, qx=q[0], qy=q[1],
                                                                      qz=q[2], qw=q[3]), **kw)

    def test_compute_ik_and_link_pose_goals(self):
        p = self.planners['panda_two']
        ready = self.poses['panda_two']['ready']
        # Hand pointing down, 0.1 m in front of panda0's base at table height + 0.4 m.
        target = self.link_goal('panda0', (0.5, 0.3, 0.5), (1.0, 0.0, 0.0, 0.0))
        res = p.compute_ik(target=target, state=positional(ready))
        self.assert_code(res, ErrorCodes.SUCCESS)
        self.assertLessEqual(res.position_error, 1e-4)
        self.assertLessEqual(res.orientation_error, 1e-3)
        self.assertEqual(list(res.solution.name), p.names)
        solution = list(res.solution.position)
        self.assertEqual(solution[7:], ready[7:], 'the other robot is where state put it')
        self.assertTrue(p.check(solution, False).valid)
        # The same target as a plan goal: panda0 ends at that solution (same seeds), panda1 at
        # its start (no composite goal given).
        g = PlanGoal(start_pose='ready', goal_link_poses=[target], time_budget=20.0, seed=1)
        run = p.run_plan(g, timeout=60.0)
        self.assert_run(run, OK, ErrorCodes.SUCCESS)
        last = p.ordered(run.result.trajectory)[-1]
        np.testing.assert_allclose(last, solution, atol=1e-9)
        # Position only, with a tolerance of 5 mm.
        loose = self.link_goal('panda0', (0.5, -0.2, 0.6), position_tolerance=5e-3,
                               orientation_tolerance=math.pi)
        res = p.compute_ik(target=loose, state=JointState())  # empty: the first named pose
        self.assert_code(res, ErrorCodes.SUCCESS)
        self.assertLessEqual(res.position_error, 5e-3)
        # Unreachable: out of reach, and reachable only inside the table.
        far = self.link_goal('panda0', (3.0, 0.0, 0.5))
        self.assert_code(p.compute_ik(target=far, state=positional(ready)),
                         ErrorCodes.NO_IK_SOLUTION, 'out of reach')
        low = self.link_goal('panda0', (0.5, 0.0, 0.0))
        self.assert_code(p.compute_ik(target=low, state=positional(ready)),
                         ErrorCodes.NO_IK_SOLUTION, 'collision')
        self.assert_refused(p, PlanGoal(start_pose='ready', goal_link_poses=[far]),
                            ErrorCodes.NO_IK_SOLUTION, 'goal_link_poses[0]', 'out of reach')
        # Bad targets are refused with the field named.
        for bad, code, field in (
                (LinkPoseGoal(robot='nobody', link='panda_hand', pose=pose(0.5, 0, 0.5)),
                 ErrorCodes.INVALID_ROBOT_OR_JOINT, 'target.robot'),
                (LinkPoseGoal(robot='panda0', link='panda_elbow', pose=pose(0.5, 0, 0.5)),
                 ErrorCodes.INVALID_ROBOT_OR_JOINT, 'target.link'),
                (self.link_goal('panda0', (2e4, 0.0, 0.5)), ErrorCodes.INVALID_REQUEST,
                 'target.pose'),
                (self.link_goal('panda0', (0.5, 0.0, 0.5), position_tolerance=-1.0),
                 ErrorCodes.INVALID_REQUEST, 'position_tolerance'),
                # No joint moves the base link: refused (once crashed the node).
                (LinkPoseGoal(robot='panda0', link='panda_link0',
                              pose=pose(0.4, 0, 0.1, qz=0.3, qw=0.95)),
                 ErrorCodes.INVALID_REQUEST, 'panda_link0')):
            with self.soft(field=field):
                self.assert_code(p.compute_ik(target=bad, state=positional(ready)), code, field)
        # A link goal for a robot that does not move; a goal of nothing at all.
        g = PlanGoal(start_pose='ready', goal_link_poses=[target], robots=['panda1'])
        self.assert_refused(p, g, ErrorCodes.INVALID_REQUEST, 'goal_link_poses[0].robot',
                            'not in robots')
        self.assert_refused(p, PlanGoal(start_pose='ready'), ErrorCodes.INVALID_REQUEST,
                            'goal_pose, goal or goal_link_poses')

    # --- assembly tasks ----------------------------------------------------------------------
    def test_plan_task(self):
        p = self.planners['panda_two']
        client = actionlib.ActionClient(p.node + '/plan_task', PlanTaskAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30.0)))
        run = Run(client, PlanTaskGoal(task='cliff')).wait(120.0)
        self.assert_run(run, OK, ErrorCodes.SUCCESS)
        r = run.result
        self.assertEqual(len(r.step_robots), 11)
        self.assertEqual(set(r.step_robots), {'panda0', 'panda1'})
        g = r.graph
        self.assertEqual(len(g.graph.robots), 2)
        self.assertEqual(len(g.objects), 11)
        self.assertEqual(sum(c.attach for c in g.changes), 11)
        self.assertEqual(sum(not c.attach for c in g.changes), 11)
        self.assertGreater(len(g.graph.edges), 0)
        self.assertEqual(len(g.graph.edges) % 4, 0)
        self.assertEqual(g.gripper_link, 'panda_hand')
        self.assertLess(r.makespan, 0.9 * r.synchronous_makespan)
        self.assertGreater(r.planning_time, 0.0)
        self.assertGreater(r.tpg_time, 0.0)
        self.assertEqual(r.tpg_threads, 2)  # the node's ~tpg_threads
        stages = [fb.stage for _, fb in run.feedback]
        self.assertEqual([s for i, s in enumerate(stages) if s not in stages[:i]],
                         ['assignment', 'planning', 'tpg'])
        # Refusals: no such task; a task written for another scene; a bad budget.
        for goal, code, names in (
                (PlanTaskGoal(task='no_such_task'), ErrorCodes.INVALID_REQUEST,
                 ('task', 'no_such_task')),
                (PlanTaskGoal(task=self.other_scene_task()), ErrorCodes.INVALID_REQUEST,
                 ('task', 'panda_four', 'panda_two')),
                (PlanTaskGoal(task='cliff', motion_time=-1.0), ErrorCodes.INVALID_REQUEST,
                 ('motion_time',))):
            with self.soft(goal=goal.task):
                bad = Run(client, goal).wait(60.0)
                self.assert_run(bad, GoalStatus.ABORTED, code)
                self.assertTrue(bad.result.message.startswith('plan_task: '),
                                bad.result.message)
                for n in names:
                    self.assertIn(n, bad.result.message)

    def other_scene_task(self):
        path = os.path.join(tempfile.mkdtemp(), 'elsewhere.yaml')
        with open(os.path.join(os.path.dirname(__file__), '..', '..', 'config', 'tasks',
                               'cliff.yaml')) as f:
            text = f.read().replace('scene: panda_two', 'scene: panda_four')
        with open(path, 'w') as f:
            f.write(text)
        return path

    def test_zz_nodes_alive(self):
        for scene in SCENES:
            p = self.planners[scene]
            self.assertTrue(p.alive(), '%s is down' % p.node)
        self.plan_ok('panda_four', 'ready', 'up')


if __name__ == '__main__':
    rospy.init_node('plan_action_test', anonymous=True)
    rostest.rosrun(PKG, 'plan_action', PlanActionTest)
