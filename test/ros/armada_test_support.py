"""Shared helpers of armada's rostests: one armada_planner node's services and actions, goal
builders, trajectory checks, marker spheres and the node's resident memory."""
import contextlib
import math
import os
import threading
import time
import xmlrpc.client

import actionlib
from actionlib.action_client import CommState
import rosgraph
import rosnode
import rospkg
import rospy
import yaml
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import Point, Pose, Quaternion
from sensor_msgs.msg import JointState
from shape_msgs.msg import SolidPrimitive
from visualization_msgs.msg import Marker

from armada.msg import CollisionObject as Obstacle
from armada.msg import (ErrorCodes, PlanAction, PlanActionFeedback, PlanActionResult, PlanGoal,
                        ShortcutAction, ShortcutActionFeedback)
from armada.srv import (AddObstacle, AllowContacts, AttachObject, CheckState, ComputeIk,
                        CheckStateRequest, DetachObject, GetScene, GetStateMarkers,
                        MoveObstacle, RemoveObstacle, SetBase, SetCollisionPair)

PKG = 'armada'
DT = 0.1           # the trajectories' time step (s)
VMAX = 1.0         # rad/s: no joint moves more than VMAX * DT between two points
TOL = 1e-5         # positions and times compared to this

CODE_NAMES = {getattr(ErrorCodes, n): n for n in dir(ErrorCodes)
              if n.isupper() and isinstance(getattr(ErrorCodes, n), int)}
STATE_NAMES = {getattr(GoalStatus, n): n for n in dir(GoalStatus)
               if n.isupper() and isinstance(getattr(GoalStatus, n), int)}

SERVICES = {
    'check_state': CheckState, 'get_state_markers': GetStateMarkers, 'get_scene': GetScene,
    'add_obstacle': AddObstacle, 'move_obstacle': MoveObstacle,
    'remove_obstacle': RemoveObstacle, 'set_base': SetBase, 'attach_object': AttachObject,
    'detach_object': DetachObject, 'allow_contacts': AllowContacts,
    'set_collision_pair': SetCollisionPair, 'compute_ik': ComputeIk,
}


def code_name(val):
    return '%s (%d)' % (CODE_NAMES.get(val, '?'), val)


def state_name(val):
    if val is None:
        return 'none yet'
    return '%s (%d)' % (STATE_NAMES.get(val, '?'), val)


def load_poses(scene):
    """Named poses of a shipped scene as flat joint lists ({} when it has no pose file)."""
    path = os.path.join(rospkg.RosPack().get_path(PKG), 'config', 'poses', scene + '.yaml')
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        doc = yaml.safe_load(f)
    return {name: [float(v) for arm in arms for v in arm] for name, arms in doc['poses'].items()}


def positional(q):
    return JointState(position=[float(v) for v in q])


def pose(x=0.0, y=0.0, z=0.0, qx=0.0, qy=0.0, qz=0.0, qw=1.0):
    return Pose(position=Point(x, y, z), orientation=Quaternion(qx, qy, qz, qw))


def obstacle(name, shape_type, dims, where):
    """where: a Pose or an (x, y, z) triple."""
    if not isinstance(where, Pose):
        where = pose(*where)
    return Obstacle(name=name, shape=SolidPrimitive(type=shape_type, dimensions=list(dims)),
                    pose=where)


def box(name, center, size):
    return obstacle(name, SolidPrimitive.BOX, size, center)


def plan_goal(start, goal, planner='rrt', time_budget=10.0, seed=1, shortcut_time=0.0):
    """start / goal: a pose name (str), a JointState, or a list of positions in scene order."""
    g = PlanGoal(planner=planner, time_budget=time_budget, seed=seed,
                 shortcut_time=shortcut_time)
    for which, value in (('start', start), ('goal', goal)):
        if isinstance(value, str):
            setattr(g, which + '_pose', value)
        elif isinstance(value, JointState):
            setattr(g, which, value)
        else:
            setattr(g, which, positional(value))
    return g


def wait_for(cond, timeout, what):
    """Polls cond() until it is true; AssertionError naming `what` after timeout seconds (a guard
    against a hang, not a bound the test asserts)."""
    deadline = time.monotonic() + timeout
    while not cond():
        if time.monotonic() > deadline:
            raise AssertionError('timed out after %.0f s waiting for %s' % (timeout, what))
        time.sleep(0.005)


class TopicLog:
    """Every message of one topic, in the order it arrives: one publisher's messages come in the
    order they were published, so this log orders what an action client cannot (its feedback
    and results come on separate topics, and rospy drops a goal's feedback that arrives after its
    result). Messages of an action's feedback or result topic carry their goal's id."""

    def __init__(self, topic, msg_type, timeout=30.0):
        self.topic = topic
        self.lock = threading.Lock()
        self.msgs = []
        self.sub = rospy.Subscriber(topic, msg_type, self._cb)
        wait_for(lambda: self.sub.get_num_connections() > 0, timeout, 'a connection to ' + topic)

    def _cb(self, msg):
        with self.lock:
            self.msgs.append(msg)

    def goal_ids(self):
        with self.lock:
            return [m.status.goal_id.id for m in self.msgs]

    def of(self, run):
        """One goal's (a Run's) feedback or results so far, in order, without their wrappers."""
        with self.lock:
            return [m.feedback if hasattr(m, 'feedback') else m.result for m in self.msgs
                    if m.status.goal_id.id == run.goal_id]

    def wait_count(self, run, n, timeout=30.0, cond=None):
        """Until n messages of the goal (matching cond, if given) arrived; returns them all."""
        def enough():
            return len([m for m in self.of(run) if cond is None or cond(m)]) >= n
        wait_for(enough, timeout, '%d message(s) of goal %s on %s' % (n, run.goal_id, self.topic))
        return self.of(run)


class Run:
    """One goal sent through an actionlib.ActionClient, with its feedback and timing.

    Not SimpleActionClient: it drops the transitions that arrive before send_goal has stored the
    new goal handle ("Got a transition callback on a goal handle that we're not tracking"), and
    this node answers fast enough for that to lose a goal's activation or even its result. Here
    the callbacks are bound to this one goal, so nothing is dropped."""

    def __init__(self, client, goal):
        self.client = client
        self.feedback = []
        self.done = threading.Event()
        self.t_sent = time.monotonic()
        self.t_active = None
        self.t_done = None
        self.state = None
        self.result = None
        self.result_stamp = None  # the result's header stamp: the server's time when it answered
        self.comm_state = None
        self.gh = client.send_goal(goal, transition_cb=self._transition,
                                   feedback_cb=self._feedback)
        self.goal_id = self.gh.comm_state_machine.action_goal.goal_id.id

    def _transition(self, gh):
        cs = gh.get_comm_state()
        self.comm_state = cs
        if cs == CommState.ACTIVE and self.t_active is None:
            self.t_active = time.monotonic()
        elif cs == CommState.DONE and not self.done.is_set():
            self.t_done = time.monotonic()
            self.state = gh.get_goal_status()
            self.result = gh.get_result()
            latest = gh.comm_state_machine.latest_result
            self.result_stamp = latest.header.stamp if latest is not None else None
            self.done.set()

    def _feedback(self, gh, fb):
        self.feedback.append((time.monotonic(), fb))

    def cancel(self):
        self.gh.cancel()

    def wait(self, timeout):
        if not self.done.wait(timeout):
            raise AssertionError('no result within %.1f s (%s)' % (timeout, self.describe()))
        return self

    def wait_acknowledged(self, timeout=30.0):
        """Until the server has acknowledged the goal (this node: accepted into its queue)."""
        wait_for(lambda: self.comm_state not in (None, CommState.WAITING_FOR_GOAL_ACK), timeout,
                 'the acknowledgement of goal ' + self.goal_id)
        return self

    def wait_running(self, timeout):
        """Until the goal is active and its first feedback arrived (it is being worked on)."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not self.done.is_set():
            if self.t_active is not None and self.feedback:
                return True
            time.sleep(0.005)
        return False

    def describe(self):
        if self.result is None:
            return ('no result after %.1f s (goal status %s, comm state %s, %s, %d feedback '
                    'messages)' % (time.monotonic() - self.t_sent, state_name(self.state), CommState.to_string(self.comm_state)
                if self.comm_state is not None else 'none',
                'active after %.3f s' % (self.t_active - self.t_sent) if self.t_active
                else 'never active', len(self.feedback)))
        return 'state %s, %s: %s' % (state_name(self.state),
                                    code_name(self.result.error_code.val), self.result.message)


class Planner:
    """One armada_planner node, by its name ('/planner_panda_two')."""

    def __init__(self, node, timeout=60.0):
        self.node = node
        for name, srv_type in SERVICES.items():
            rospy.wait_for_service('%s/%s' % (node, name), timeout=timeout)
            setattr(self, name, rospy.ServiceProxy('%s/%s' % (node, name), srv_type))
        self.plan_client = self.new_plan_client()
        self.shortcut_client = self.new_shortcut_client()
        # Every Plan / Shortcut goal's feedback and results, from any client, in the order the
        # node published them.
        self.plan_feedback = TopicLog(node + '/plan/feedback', PlanActionFeedback)
        self.plan_results = TopicLog(node + '/plan/result', PlanActionResult)
        self.shortcut_feedback = TopicLog(node + '/shortcut/feedback', ShortcutActionFeedback)
        self.refresh()

    def new_plan_client(self, timeout=30.0):
        c = actionlib.ActionClient(self.node + '/plan', PlanAction)
        if not c.wait_for_server(rospy.Duration(timeout)):
            raise AssertionError('no action server %s/plan' % self.node)
        return c

    def new_shortcut_client(self, timeout=30.0):
        c = actionlib.ActionClient(self.node + '/shortcut', ShortcutAction)
        if not c.wait_for_server(rospy.Duration(timeout)):
            raise AssertionError('no action server %s/shortcut' % self.node)
        return c

    def refresh(self):
        self.scene = self.get_scene()
        self.robots = [r.name for r in self.scene.robots]
        self.names = []
        self.lower = []
        self.upper = []
        self.robot_of = []
        for i, r in enumerate(self.scene.robots):
            for j in r.joint_names:
                self.names.append(j if '/' in j else '%s/%s' % (r.name, j))
                self.robot_of.append(i)
            self.lower += list(r.lower_limits)
            self.upper += list(r.upper_limits)
        return self.scene

    @property
    def dof(self):
        return len(self.names)

    # --- services ---------------------------------------------------------------------------
    def check(self, q, all_contacts=False):
        state = q if isinstance(q, JointState) else positional(q)
        return self.check_state(CheckStateRequest(state=state, all_contacts=all_contacts))

    def is_free(self, q):
        res = self.check(q)
        if res.error_code.val != ErrorCodes.SUCCESS:
            raise AssertionError('check_state refused %s: %s %s'
                                 % (list(q), code_name(res.error_code.val), res.message))
        return res.valid

    def spheres(self, q):
        res = self.get_state_markers(state=positional(q), ns='test')
        if res.error_code.val != ErrorCodes.SUCCESS:
            raise AssertionError('get_state_markers: %s %s'
                                 % (code_name(res.error_code.val), res.message))
        return marker_spheres(res.markers)

    # --- actions ----------------------------------------------------------------------------
    def run_plan(self, goal, timeout=60.0, client=None):
        return Run(client or self.plan_client, goal).wait(timeout)

    def run_shortcut(self, goal, timeout=60.0, client=None):
        return Run(client or self.shortcut_client, goal).wait(timeout)

    def drain(self, timeout=60.0):
        """Until every goal queued so far has ended: the worker takes goals in order, and refuses
        one with an unknown planner at once, so that goal's refusal comes after them. (A
        cancel-all still on its way may catch the probe in the queue: then another.)"""
        deadline = time.monotonic() + timeout
        while True:
            probe = Run(self.plan_client, PlanGoal(planner='queue_probe'))
            probe.wait(max(1.0, deadline - time.monotonic()))
            if probe.state == GoalStatus.ABORTED:
                return
            if time.monotonic() > deadline:
                raise AssertionError('%s: the queue did not drain: %s'
                                     % (self.node, probe.describe()))

    # --- process ----------------------------------------------------------------------------
    def pid(self):
        master = rosgraph.Master('/armada_test')
        uri = rosnode.get_api_uri(master, self.node, skip_cache=True)
        if not uri:
            raise AssertionError('node %s is not registered' % self.node)
        code, msg, pid = xmlrpc.client.ServerProxy(uri).getPid('/armada_test')
        if code != 1:
            raise AssertionError('getPid(%s): %s' % (self.node, msg))
        return int(pid)

    def rss_kb(self):
        with open('/proc/%d/status' % self.pid()) as f:
            for line in f:
                if line.startswith('VmRSS:'):
                    return int(line.split()[1])
        raise AssertionError('no VmRSS for %s' % self.node)

    def alive(self):
        return rosnode.rosnode_ping(self.node, max_count=1)

    # --- trajectories -----------------------------------------------------------------------
    def ordered(self, traj):
        """The trajectory's points as lists in scene order (joint names checked)."""
        index = {n: i for i, n in enumerate(traj.joint_names)}
        if sorted(index) != sorted(self.names) or len(index) != len(traj.joint_names):
            raise AssertionError('joint names %s, want %s' % (list(traj.joint_names), self.names))
        return [[p.positions[index[n]] for n in self.names] for p in traj.points]


def marker_spheres(markers):
    """(centre (x, y, z), radius) of every sphere in a MarkerArray: SPHERE markers and the points
    of SPHERE_LIST markers (marker pose applied; scale.x is the diameter)."""
    import numpy as np
    out = []
    for m in markers.markers:
        if m.action not in (Marker.ADD,):
            continue
        p = m.pose.position
        o = m.pose.orientation
        t = np.array([p.x, p.y, p.z])
        qx, qy, qz, qw = o.x, o.y, o.z, o.w
        n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw) or 1.0
        qx, qy, qz, qw = qx / n, qy / n, qz / n, qw / n
        rot = np.array([
            [1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
            [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
            [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)]])
        if m.type == Marker.SPHERE:
            out.append((t, m.scale.x / 2.0))
        elif m.type == Marker.SPHERE_LIST:
            for pt in m.points:
                out.append((t + rot.dot([pt.x, pt.y, pt.z]), m.scale.x / 2.0))
    return out


def interpolate(a, b, s):
    return [x + s * (y - x) for x, y in zip(a, b)]


def straight_steps(planner, a, b):
    """Steps of the straight motion a -> b at full speed: its largest per-robot L1 distance over
    VMAX * DT, rounded up (the planner's timing rule)."""
    per_robot = [0.0] * len(planner.robots)
    for i, (x, y) in enumerate(zip(a, b)):
        per_robot[planner.robot_of[i]] += abs(y - x)
    return int(math.ceil(max(per_robot) / (VMAX * DT) - 1e-6))


class Asserts:
    """unittest.TestCase mixin. soft(): a block whose failure is recorded and the test goes on;
    the test then fails in tearDown with every recorded failure (unlike subTest, whose failures
    rosunit's XML report drops)."""

    @contextlib.contextmanager
    def soft(self, **label):
        try:
            yield
        except AssertionError as e:
            if not hasattr(self, '_soft'):
                self._soft = []
            self._soft.append('[%s] %s' % (', '.join('%s=%s' % kv for kv in label.items()), e))

    def tearDown(self):
        soft, self._soft = getattr(self, '_soft', []), []
        if soft:
            self.fail('%d check(s) failed:\n  ' % len(soft) + '\n  '.join(soft))

    def assert_code(self, res, code, *substrings):
        """A service response or action result has this code; a refusal comes with a message
        that contains each substring (the field or name at fault)."""
        self.assertEqual(res.error_code.val, code, 'want %s, got %s: %s' % (
            code_name(code), code_name(res.error_code.val), res.message))
        if code != ErrorCodes.SUCCESS:
            self.assertTrue(res.message, 'a refusal must come with a message')
        for s in substrings:
            self.assertIn(s, res.message, 'message should name %r' % s)

    def assert_run(self, run, state, code, *substrings):
        self.assertIsNotNone(run.result, run.describe())
        self.assertEqual(run.state, state, 'want %s, got %s' % (state_name(state), run.describe()))
        self.assert_code(run.result, code, *substrings)

    def assert_refused(self, planner, goal, code, *substrings, action='plan'):
        """A goal refused with ABORTED + code, its message naming the field (a subtest: a
        failure is reported and the test goes on)."""
        with self.soft(refused=code_name(code), names=substrings):
            return self._assert_refused(planner, goal, code, *substrings, action=action)

    def _assert_refused(self, planner, goal, code, *substrings, action='plan'):
        if action == 'plan':
            run = planner.run_plan(goal, timeout=30.0)
        else:
            run = planner.run_shortcut(goal, timeout=30.0)
        self.assert_run(run, GoalStatus.ABORTED, code)
        # Every refusal starts with the action's name ("plan: start: ..."), once: a prefix said
        # twice ("goal: goal: in collision") reads as a stutter. The field must be named after it.
        message = run.result.message
        prefix = action + ': '
        self.assertTrue(message.startswith(prefix), 'message %r should start with %r' %
                        (message, prefix))
        body = message[len(prefix):]
        head = body.split(': ')
        self.assertFalse(len(head) > 1 and head[0] == head[1],
                         'message %r repeats its prefix' % message)
        for s in substrings:
            self.assertIn(s, body, 'message %r should name %r' % (run.result.message, s))
        self.assertEqual(len(run.result.trajectory.points), 0, 'a refused goal has no trajectory')
        return run

    def assert_trajectory(self, planner, traj, start=None, goal=None, check_collisions=True):
        """Joint names robot/joint, one point per DT from 0, no joint faster than VMAX, the given
        start and goal, and (through the node's own ~check_state) every point collision-free.
        Returns the points in scene order."""
        self.assertGreaterEqual(len(traj.points), 1, 'empty trajectory')
        for n in traj.joint_names:
            robot, _, joint = n.partition('/')
            self.assertTrue(robot and joint, 'joint name %r is not robot/joint' % n)
        points = planner.ordered(traj)
        for i, p in enumerate(traj.points):
            self.assertEqual(len(p.positions), len(traj.joint_names), 'point %d' % i)
            t = p.time_from_start.to_sec()
            self.assertAlmostEqual(t, i * DT, delta=1e-6,
                                   msg='point %d at %.9f s, want %.1f s' % (i, t, i * DT))
            for v in p.positions:
                self.assertTrue(math.isfinite(v), 'point %d: %s' % (i, list(p.positions)))
        for i in range(1, len(points)):
            step = max(abs(a - b) for a, b in zip(points[i - 1], points[i]))
            self.assertLessEqual(step, VMAX * DT + 1e-6,
                                 'a joint moves %.6f rad between points %d and %d' % (step, i - 1, i))
        for i, q in enumerate(points):
            for k, v in enumerate(q):
                self.assertTrue(planner.lower[k] - 1e-9 <= v <= planner.upper[k] + 1e-9,
                                'point %d: %s = %f outside its limits' % (i, planner.names[k], v))
        if start is not None:
            self.assertEqual(len(start), len(points[0]))
            for a, b in zip(points[0], start):
                self.assertAlmostEqual(a, b, delta=TOL, msg='first point is not the start')
        if goal is not None:
            for a, b in zip(points[-1], goal):
                self.assertAlmostEqual(a, b, delta=TOL, msg='last point is not the goal')
        if check_collisions:
            for i, p in enumerate(traj.points):
                state = JointState(name=list(traj.joint_names), position=list(p.positions))
                res = planner.check(state, all_contacts=True)
                self.assert_code(res, ErrorCodes.SUCCESS)
                self.assertTrue(res.valid, 'point %d (t = %.1f s) collides: %s' % (
                    i, i * DT, [(c.kind, c.first, c.second) for c in res.contacts]))
        return points

    def assert_makespan(self, traj, makespan):
        last = traj.points[-1].time_from_start.to_sec() if traj.points else 0.0
        self.assertAlmostEqual(makespan, last, delta=1e-6,
                               msg='makespan %.6f but the last point is at %.6f' % (makespan, last))

    def assert_names_any(self, message, substrings):
        self.assertTrue(any(s in message for s in substrings),
                        'message %r should name one of %s' % (message, substrings))

    def assert_names_contact(self, planner, q, message):
        """The message names a colliding pair of q (both parts, as ~check_state reports them)."""
        res = planner.check(q, all_contacts=True)
        self.assertFalse(res.valid)
        pairs = [(c.first, c.second) for c in res.contacts]
        self.assertTrue(any(a in message and b in message for a, b in pairs),
                        'message %r names none of the colliding pairs %s' % (message, pairs))


# panda_single, one arm: S points the arm to -y, G (its mirror image) to +y. Both are free, and
# RRT joins them in milliseconds. WALLS close the plane y = 0 except a 0.32 m x 0.32 m hole
# around the base (|x| < 0.16, z < 0.42) that only the base and shoulder fit through: every
# motion from S to G would have to take the elbow through the wall, so with WALLS no plan exists
# and a Plan goal runs until its budget is spent (TIMED_OUT) or it is cancelled.
SINGLE_START = [-1.5708, 1.0, 0.0, -0.75, 0.0, 2.0, 0.785]
SINGLE_GOAL = [1.5708, 1.0, 0.0, -0.75, 0.0, 2.0, 0.785]
WALLS = [('wall_a', (0.83, 0.0, 0.6), (1.34, 0.02, 2.4)),
         ('wall_b', (-0.83, 0.0, 0.6), (1.34, 0.02, 2.4)),
         ('wall_c', (0.0, 0.0, 1.11), (0.32, 0.02, 1.38))]


class walled_off:
    """Context: WALLS added to a panda_single planner, removed on the way out."""

    def __init__(self, test, planner):
        self.test = test
        self.planner = planner

    def __enter__(self):
        for name, center, size in WALLS:
            res = self.planner.add_obstacle(obstacle=box(name, center, size))
            self.test.assert_code(res, ErrorCodes.SUCCESS)
        self.test.assertTrue(self.planner.is_free(SINGLE_START), 'start collides with the walls')
        self.test.assertTrue(self.planner.is_free(SINGLE_GOAL), 'goal collides with the walls')
        return self

    def remove(self):
        for name, _, _ in WALLS:
            self.test.assert_code(self.planner.remove_obstacle(name=name), ErrorCodes.SUCCESS)
        self.removed = True

    def __exit__(self, *exc):
        # Whatever goals a failed test left running or queued: cancel them all (an empty goal
        # id cancels every goal of the server), and wait until they ended, so that they do not
        # hold up the next test.
        self.planner.plan_client.cancel_all_goals()
        self.planner.drain()
        if not getattr(self, 'removed', False):
            for name, _, _ in WALLS:
                self.planner.remove_obstacle(name=name)
        return False


def pose_key(p, places=6):
    q = [p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w]
    # q and -q are the same rotation.
    lead = next((v for v in reversed(q) if abs(v) > 1e-9), 1.0)
    if lead < 0:
        q = [-v for v in q]
    return tuple(round(v, places) + 0.0 for v in
                 [p.position.x, p.position.y, p.position.z] + q)


def scene_key(scene, places=6):
    """A GetScene response as a comparable value (floats rounded, quaternion signs made equal)."""
    def floats(xs):
        return tuple(round(v, places) + 0.0 for v in xs)
    return (
        scene.name,
        tuple((r.name, r.model, pose_key(r.base, places), tuple(r.joint_names),
               floats(r.lower_limits), floats(r.upper_limits)) for r in scene.robots),
        tuple(sorted((o.name, o.shape.type, floats(o.shape.dimensions), pose_key(o.pose, places))
                     for o in scene.obstacles)),
        tuple(sorted((a.name, a.robot, a.link, a.shape.type, floats(a.shape.dimensions),
                      pose_key(a.pose, places), tuple(sorted(a.allowed_contacts)))
                     for a in scene.attachments)),
        tuple(sorted((c.first, c.second, c.enabled) for c in scene.collision_pairs)),
        tuple(sorted(scene.pose_names)),
    )
