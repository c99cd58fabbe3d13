#!/usr/bin/python3
"""armada demo client: plan between two named poses of the planner's scene, then execute the
plan on the arms' controllers (~execute, the default of launch/demo.launch) or animate it.

Waits for the planner node, reads its scene (~get_scene) for the named poses, sends one Plan goal
(~plan: RRT or CBS, then DTS shortcutting) and prints, one per line on stdout:

    scene: panda_four
    start -> goal: ready -> up
    planning time: 0.214 ms
    makespan before shortcutting: 3.40 s
    makespan after shortcutting: 2.10 s
    shortcut time: 1.000 s

With ~execute it plans from where the arms stand (start_from_current: the simulated controllers
start at ~start_pose) with the temporal plan graph, sends the graph to the executor
(~executor_ns/execute) with the delay model ~delays and seed ~delay_seed, and adds:

    tpg makespan: 2.30 s (4 edges)
    delays: mild (seed 1)
    executed makespan: 2.62 s
    waits: panda0 0.00 s, panda1 0.31 s
    collisions: 0

With ~task (an assembly task: a name under config/tasks/ or a path) it plans the task on the
planner's scene instead (~plan_task, with ~tpg_shortcut_time s of TPG shortcutting; the arms
stand at the task's home), executes its multi-modal graph with its parts on the executor, and
prints:

    scene: panda_two
    task: cliff (11 steps: panda0 6, panda1 5)
    planning time: 0.89 s (assignment 0.003 s, motions 0.64 s, tpg 0.23 s)
    tpg shortcut time: 1.00 s
    makespan one arm at a time: 265.80 s
    tpg makespan: 209.20 s (built 236.20 s)
    delays: mild (seed 1)
    executed makespan: 231.55 s
    waits: panda0 20.13 s, panda1 42.87 s
    collisions: 0
    parts where planned: 11 of 11 (worst 0.05 mm)

or, when a goal fails, `error: CODE_NAME (value): message` and a non-zero exit. Without
~execute it animates the trajectory in real time: for each point, the robots' spheres at that state
(~get_state_markers, namespace "trajectory") as a visualization_msgs/MarkerArray on the latched
topic ~trajectory_markers. It exits 0 after the animation, so that roslaunch with
required="true" ends.

Parameters (private):
  ~planner_ns           the planner node's namespace (/armada_planner)
  ~start_pose, ~goal_pose  named poses; empty (default): the first two pose names that work
                        (a start or goal in collision is skipped, up to ~max_attempts goals)
  ~planner              rrt (default) or cbs
  ~time_budget          planning budget in seconds (10)
  ~shortcut_time        DTS budget in seconds after planning (1.0; 0 = none)
  ~seed                 planner seed (0: the node's default, 1)
  ~animate              publish the animation (true)
  ~loops                times to play it (1; 0 = until shut down)
  ~wait_for_subscriber  seconds to wait for a subscriber (RViz) before animating (0)
  ~wait_timeout         seconds to wait for the planner's services and actions (60)
  ~max_attempts         goals to try when the poses are not given (5)
  ~status_file          if set, the exit status is written there (roslaunch does not pass it on)
  ~execute              plan from the current state, build the TPG and execute it (false)
  ~executor_ns          the executor node's namespace (/armada_executor)
  ~delays, ~delay_seed  the simulated controllers' delay model and seed (mild, 1)
  ~task                 an assembly task to plan and execute instead of one motion ("")
  ~tpg_shortcut_time    seconds of TPG shortcutting of the task's graph (1.0)
"""

import sys
import time

import actionlib
import rosgraph
import rospy
from actionlib_msgs.msg import GoalStatus
from sensor_msgs.msg import JointState
from visualization_msgs.msg import MarkerArray

from armada.msg import (ErrorCodes, ExecuteTpgAction, ExecuteTpgGoal, PlanAction, PlanGoal,
                        PlanTaskAction, PlanTaskGoal)
from armada.srv import GetScene, GetStateMarkers

CODE_NAMES = {v: k for k, v in vars(ErrorCodes).items() if k.isupper() and isinstance(v, int)}
STATE_NAMES = {v: k for k, v in vars(GoalStatus).items() if k.isupper() and isinstance(v, int)}


class DemoError(Exception):
    """A failure to report as `error: ...` on stdout."""


def out(line):
    print(line, flush=True)


def code_name(val):
    return "%s (%d)" % (CODE_NAMES.get(val, "UNKNOWN_CODE"), val)


def secs(t):
    """Seconds for people: milliseconds below 10 ms (a straight-line plan takes microseconds)."""
    return "%.3f ms" % (t * 1e3) if 0 < t < 0.01 else "%.3f s" % t


def param(name, default):
    return rospy.get_param("~" + name, default)


def result_within(client, limit, action, doing):
    """Waits up to `limit` s for the goal sent on `client` (the action's name `action`); its
    result, or a DemoError (the goal cancelled on a time-out)."""
    if not client.wait_for_result(rospy.Duration(limit)):
        if rospy.is_shutdown():
            raise rospy.ROSInterruptException("shut down while " + doing)
        client.cancel_goal()
        raise DemoError("no result from %s within %g s (goal cancelled)" % (action, limit))
    r = client.get_result()
    if r is None:
        raise DemoError("%s ended %s without a result"
                        % (action, STATE_NAMES.get(client.get_state())))
    return r


class Demo:
    def __init__(self):
        ns = str(param("planner_ns", "/armada_planner")).rstrip("/")
        self.ns = ns
        self.start_pose = str(param("start_pose", ""))
        self.goal_pose = str(param("goal_pose", ""))
        self.planner = str(param("planner", "rrt"))
        self.time_budget = float(param("time_budget", 10.0))
        self.shortcut_time = float(param("shortcut_time", 1.0))
        self.seed = int(param("seed", 0))
        self.animate = bool(param("animate", True))
        self.loops = int(param("loops", 1))
        self.wait_for_subscriber = float(param("wait_for_subscriber", 0.0))
        self.wait_timeout = float(param("wait_timeout", 60.0))
        self.max_attempts = max(1, int(param("max_attempts", 5)))
        self.execute = bool(param("execute", False))
        self.executor_ns = str(param("executor_ns", "/armada_executor")).rstrip("/")
        self.delays = str(param("delays", "mild"))
        self.delay_seed = int(param("delay_seed", 1))
        self.task = str(param("task", ""))
        self.tpg_shortcut_time = float(param("tpg_shortcut_time", 1.0))
        self.planned = False  # set once a trajectory is in hand

    def wait_for_planner(self):
        for srv in ("get_scene", "get_state_markers"):
            try:
                rospy.wait_for_service(self.ns + "/" + srv, timeout=self.wait_timeout)
            except rospy.ROSException:
                raise DemoError("planner not available: service %s/%s did not appear within %g s"
                                % (self.ns, srv, self.wait_timeout))
        # Persistent: a fresh connection per call fails now and then under load ("unable to
        # receive data from sender", a known roscpp issue); one kept connection does not.
        self.get_scene = rospy.ServiceProxy(self.ns + "/get_scene", GetScene, persistent=True)
        self.get_markers = rospy.ServiceProxy(self.ns + "/get_state_markers", GetStateMarkers,
                                              persistent=True)
        self.plan_client = actionlib.SimpleActionClient(self.ns + "/plan", PlanAction)
        if not self.plan_client.wait_for_server(rospy.Duration(self.wait_timeout)):
            raise DemoError("planner not available: action %s/plan did not appear within %g s"
                            % (self.ns, self.wait_timeout))

    def pairs(self, pose_names):
        """Candidate (start, goal) pairs in order: the given names, else the scene's poses.
        Executing, the start is where the arms stand: ~start_pose, else the first pose (where
        the simulated controllers start)."""
        if self.execute and pose_names:
            start = self.start_pose or pose_names[0]
            goals = [self.goal_pose] if self.goal_pose else [p for p in pose_names if p != start]
            return [start], goals
        starts = [self.start_pose] if self.start_pose else list(pose_names)
        goals = [self.goal_pose] if self.goal_pose else list(pose_names)
        if not starts or not goals:
            raise DemoError("scene has no named poses (get_scene returned pose_names [])"
                            " and ~start_pose / ~goal_pose are not both set")
        return starts, goals

    def plan(self, start, goal):
        """Sends one Plan goal and waits; returns (state, result)."""
        g = PlanGoal(start_pose=start, goal_pose=goal, planner=self.planner,
                     time_budget=self.time_budget, seed=self.seed,
                     shortcut_time=self.shortcut_time)
        if self.execute:  # from where the arms stand, with the graph to execute
            g.start_pose = ""
            g.start_from_current = True
            g.build_tpg = True
        self.plan_client.send_goal(g)
        # The node bounds planning and shortcutting by their budgets; allow for queueing.
        limit = (self.time_budget if self.time_budget > 0 else 10.0) + self.shortcut_time + 60.0
        if not self.plan_client.wait_for_result(rospy.Duration(limit)):
            if rospy.is_shutdown():
                raise rospy.ROSInterruptException("shut down while planning")
            self.plan_client.cancel_goal()
            raise DemoError("no result from %s/plan within %g s (goal cancelled)"
                            % (self.ns, limit))
        return self.plan_client.get_state(), self.plan_client.get_result()

    def choose_and_plan(self, pose_names):
        starts, goals = self.pairs(pose_names)
        explicit = bool(self.goal_pose if self.execute else self.start_pose and self.goal_pose)
        attempts = 0
        si = 0
        while si < len(starts):
            start = starts[si]
            si += 1
            for goal in goals:
                if goal == start and not explicit:
                    continue
                attempts += 1
                state, result = self.plan(start, goal)
                code = result.error_code.val if result is not None else None
                if state == GoalStatus.SUCCEEDED and code == ErrorCodes.SUCCESS:
                    return start, goal, result
                if result is None:
                    msg = "goal ended %s without a result" % STATE_NAMES.get(state, state)
                    raise DemoError("%s -> %s: %s" % (start, goal, msg))
                failure = "%s: %s" % (code_name(code), result.message)
                if state == GoalStatus.SUCCEEDED or code == ErrorCodes.SUCCESS:
                    raise DemoError("%s -> %s: goal ended %s with error code %s"
                                    % (start, goal, STATE_NAMES.get(state, state), failure))
                # Only when the names were not given: move on to the next candidate pose.
                # (Executing, a graph that cannot be built fails as PLANNING_FAILED too.)
                retry = (not explicit and attempts < self.max_attempts and code in (
                    ErrorCodes.START_STATE_IN_COLLISION, ErrorCodes.GOAL_IN_COLLISION,
                    ErrorCodes.PLANNING_FAILED, ErrorCodes.TIMED_OUT))
                if not retry:
                    out("start -> goal: %s -> %s" % (start, goal))
                    raise DemoError(failure)
                rospy.logwarn("demo_client: %s -> %s: %s; trying the next pose", start, goal,
                              failure)
                if code == ErrorCodes.START_STATE_IN_COLLISION and not self.start_pose:
                    break  # this start is unusable: next start
        raise DemoError("no pair of the scene's named poses could be planned (%d attempts)"
                        % attempts)

    def markers_at(self, names, positions):
        resp = self.get_markers(state=JointState(name=list(names), position=list(positions)),
                                ns="trajectory")
        if resp.error_code.val != ErrorCodes.SUCCESS:
            raise DemoError("%s/get_state_markers: %s: %s"
                            % (self.ns, code_name(resp.error_code.val), resp.message))
        return resp.markers

    def play(self, trajectory):
        pub = rospy.Publisher("~trajectory_markers", MarkerArray, queue_size=1, latch=True)
        frames = [(p.time_from_start.to_sec(), self.markers_at(trajectory.joint_names, p.positions))
                  for p in trajectory.points]
        rospy.loginfo("demo_client: animating %d states on %s (%s)", len(frames),
                      pub.resolved_name,
                      "until shut down" if self.loops <= 0 else "%d time(s)" % self.loops)
        deadline = time.monotonic() + self.wait_for_subscriber
        while pub.get_num_connections() == 0 and time.monotonic() < deadline:
            rospy.sleep(0.1)
        loop = 0
        while not rospy.is_shutdown() and (self.loops <= 0 or loop < self.loops):
            if loop > 0:
                rospy.sleep(1.0)  # rest at the goal before starting over
            t0 = time.monotonic()
            for t, markers in frames:
                wait = t0 + t - time.monotonic()
                if wait > 0:
                    rospy.sleep(wait)
                if rospy.is_shutdown():
                    return
                pub.publish(markers)
            loop += 1
        rospy.sleep(0.5)  # let the last message go out before the node ends

    def run(self):
        self.wait_for_planner()
        scene = self.get_scene()
        out("scene: %s" % scene.name)
        if self.task:
            return self.run_task()
        start, goal, result = self.choose_and_plan(scene.pose_names)
        out("start -> goal: %s -> %s" % (start, goal))
        out("planning time: %s" % secs(result.planning_time))
        out("makespan before shortcutting: %.2f s" % result.makespan_before_shortcut)
        out("makespan after shortcutting: %.2f s" % result.makespan)
        out("shortcut time: %s" % secs(result.shortcut_time))
        if not result.trajectory.points:
            raise DemoError("%s/plan succeeded with an empty trajectory" % self.ns)
        self.planned = True
        if self.execute:
            self.run_execution(result.tpg)
        elif self.animate:
            self.play(result.trajectory)

    def wait_for_viewer(self, topic):
        """Up to ~wait_for_subscriber seconds until something (RViz) subscribes to `topic`."""
        deadline = time.monotonic() + self.wait_for_subscriber
        master = rosgraph.Master(rospy.get_name())
        while time.monotonic() < deadline and not rospy.is_shutdown():
            subscribed = dict(master.getSystemState()[1]).get(topic, [])
            if any(node != rospy.get_name() for node in subscribed):
                return
            rospy.sleep(0.2)

    def run_task(self):
        client = actionlib.SimpleActionClient(self.ns + "/plan_task", PlanTaskAction)
        if not client.wait_for_server(rospy.Duration(self.wait_timeout)):
            raise DemoError("planner not available: action %s/plan_task did not appear within %g s"
                            % (self.ns, self.wait_timeout))
        client.send_goal(PlanTaskGoal(task=self.task, seed=self.seed,
                                      tpg_shortcut_time=self.tpg_shortcut_time))
        # The node bounds each motion; a long task takes minutes.
        r = result_within(client, 3600.0, self.ns + "/plan_task", "planning")
        if r.error_code.val != ErrorCodes.SUCCESS:
            raise DemoError("plan_task: %s: %s" % (code_name(r.error_code.val), r.message))
        arms = {}
        for name in r.step_robots:
            arms[name] = arms.get(name, 0) + 1
        out("task: %s (%d steps: %s)" % (self.task, len(r.step_robots),
                                         ", ".join("%s %d" % a for a in sorted(arms.items()))))
        out("planning time: %.2f s (assignment %.3f s, motions %.2f s, tpg %.2f s)"
            % (r.assignment_time + r.planning_time + r.tpg_time, r.assignment_time,
               r.planning_time, r.tpg_time))
        out("tpg shortcut time: %.2f s" % r.tpg_shortcut_time)
        out("makespan one arm at a time: %.2f s" % r.synchronous_makespan)
        out("tpg makespan: %.2f s (built %.2f s)" % (r.makespan, r.built_makespan))
        self.planned = True
        # Where the plan leaves each part: its last release.
        planned = {}
        for c in r.graph.changes:
            if not c.attach:
                planned[c.object] = c.pose.position
        executed = self.run_execution(None, modal_graph=r.graph)
        worst, placed = 0.0, 0
        for part in executed.parts:
            want = planned.get(part.name)
            if want is None:
                continue
            at = part.pose.position
            err = ((at.x - want.x) ** 2 + (at.y - want.y) ** 2 + (at.z - want.z) ** 2) ** 0.5
            worst = max(worst, err)
            placed += err <= 2e-3
        out("parts where planned: %d of %d (worst %.2f mm)" % (placed, len(planned), worst * 1e3))
        if placed != len(planned):
            raise DemoError("%d part(s) more than 2 mm from where the plan leaves them"
                            % (len(planned) - placed))
        if self.loops <= 0:  # with RViz: keep the scene up until the launch is stopped
            rospy.spin()

    def run_execution(self, graph, modal_graph=None):
        """Runs a graph (or a multi-modal one) on the executor; returns the result."""
        if graph is not None:
            out("tpg makespan: %.2f s (%d edges)" % (graph.makespan, len(graph.edges) // 4))
        client = actionlib.SimpleActionClient(self.executor_ns + "/execute", ExecuteTpgAction)
        if not client.wait_for_server(rospy.Duration(self.wait_timeout)):
            raise DemoError("executor not available: action %s/execute did not appear within %g s"
                            % (self.executor_ns, self.wait_timeout))
        self.wait_for_viewer(self.executor_ns + "/execution_markers")
        out("delays: %s (seed %d)" % (self.delays, self.delay_seed))
        goal = ExecuteTpgGoal(delays=self.delays, delay_seed=self.delay_seed)
        if modal_graph is not None:
            goal.modal_graph = modal_graph
        else:
            goal.graph = graph
        client.send_goal(goal)
        makespan = (modal_graph.graph if modal_graph is not None else graph).makespan
        r = result_within(client, 30.0 + 10.0 * makespan, self.executor_ns + "/execute",
                          "executing")
        if r.error_code.val == ErrorCodes.SUCCESS:
            out("executed makespan: %.2f s" % r.executed_makespan)
            out("waits: " + ", ".join("%s %.2f s" % (n, w)
                                      for n, w in zip(r.robot_names, r.wait_time)))
        out("collisions: %d" % len(r.contacts))
        if r.error_code.val != ErrorCodes.SUCCESS:
            raise DemoError("execute: %s: %s" % (code_name(r.error_code.val), r.message))
        if modal_graph is None and self.loops <= 0:  # with RViz: keep the scene up until stopped
            rospy.spin()
        return r


def main():
    rospy.init_node("demo_client")
    status_file = str(rospy.get_param("~status_file", ""))
    demo = Demo()
    rc = 1
    try:
        demo.run()
        rc = 0
    except DemoError as e:
        out("error: %s" % e)
    except rospy.ServiceException as e:
        out("error: service call failed: %s" % e)
    except rospy.ROSInterruptException:
        # Shut down (Ctrl-C, RViz closed): fine once the plan is in hand.
        rc = 0 if demo.planned else 1
        if rc:
            out("error: shut down before the plan was done")
    if status_file:
        with open(status_file, "w") as f:
            f.write("%d\n" % rc)
    return rc


if __name__ == "__main__":
    sys.exit(main())
