#!/usr/bin/python3
"""rostest for armada_planner's scene services on panda_two: each change shows in ~get_scene and
in ~check_state as it should, and each bad request is refused with the right code and a message
naming the field, leaving the scene as it was."""
import math
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
from geometry_msgs.msg import Pose
from sensor_msgs.msg import JointState
from shape_msgs.msg import SolidPrimitive
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import Marker, MarkerArray

from armada.msg import AttachedObject, ErrorCodes
from armada.msg import CollisionObject as Obstacle
from armada_test_support import (Asserts, Planner, box, load_poses, obstacle, pose, pose_key,
                                 scene_key, wait_for)

PKG = 'armada'
NODE = '/planner_scene'
POSES = load_poses('panda_two')
READY = POSES['ready']
REACH = [0.0, 1.2, 0.0, -0.3, 0.0, 1.5, 0.0]
ARMS_IN_EACH_OTHER = REACH + REACH          # the forearms overlap above the table's middle
PANDA_LINKS = ['panda_link%d' % i for i in range(8)] + ['panda_hand', 'panda_leftfinger',
                                                        'panda_rightfinger']
# Inside panda0's base sphere (panda_link0: 0.08 m at 0.05 m above its base at (0.4, 0, 0.1)):
# whatever the joints, an obstacle here collides with panda0.
ON_PANDA0_BASE = (0.4, 0.0, 0.15)
FAR_AWAY = (0.0, 0.0, 2.5)                  # out of every arm's reach
CAPSULE = Obstacle.CAPSULE
INVALID_REQUEST = ErrorCodes.INVALID_REQUEST
UNKNOWN = ErrorCodes.INVALID_ROBOT_OR_JOINT


def attached(name, radius, xyz=(0.0, 0.0, 0.0), robot='panda0', link='panda_hand',
             allowed=()):
    return AttachedObject(name=name, robot=robot, link=link,
                          shape=SolidPrimitive(type=SolidPrimitive.SPHERE, dimensions=[radius]),
                          pose=pose(*xyz), allowed_contacts=list(allowed))


def kinds(res):
    return {c.kind for c in res.contacts}


def pairs(res):
    return [(c.kind, c.first, c.second) for c in res.contacts]


def pair_call(planner, first, second, enabled):
    return planner.set_collision_pair(first=first, second=second, enabled=enabled)


def exact_pose(p):
    return (p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y,
            p.orientation.z, p.orientation.w)


def exact(scene):
    """Every pose of a GetScene response, unrounded."""
    return ([exact_pose(r.base) for r in scene.robots],
            sorted((o.name, exact_pose(o.pose)) for o in scene.obstacles))


def spheres_key(spheres):
    return sorted((tuple(c), r) for c, r in spheres)


def pose_tuple(p):
    """Position and orientation, the quaternion's sign made canonical."""
    return pose_key(p, 9)


class SceneServicesTest(Asserts, unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.p = Planner(NODE)
        cls.initial = cls.p.get_scene()
        cls.tf_lock = threading.Lock()
        cls.tf = {}
        cls.marker_msgs = []
        rospy.Subscriber('/tf_static', TFMessage, cls.on_tf)
        rospy.Subscriber(NODE + '/scene_markers', MarkerArray, cls.on_markers)

    @classmethod
    def on_tf(cls, msg):
        with cls.tf_lock:
            for t in msg.transforms:
                cls.tf[t.child_frame_id] = t

    @classmethod
    def on_markers(cls, msg):
        cls.marker_msgs.append((time.monotonic(), msg))

    def setUp(self):
        self.assertEqual(self.key(), scene_key(self.initial),
                         'an earlier test left the scene changed')

    def tearDown(self):
        # Undo whatever a failing test left behind, so the next test starts clean.
        now = self.p.get_scene()
        for o in now.obstacles:
            if o.name not in {x.name for x in self.initial.obstacles}:
                self.p.remove_obstacle(name=o.name)
        for a in now.attachments:
            self.p.detach_object(name=a.name)
        for r0, r1 in zip(self.initial.robots, now.robots):
            if scene_key(self.initial) != scene_key(now):
                self.p.set_base(robot=r0.name, pose=r0.base)
        Asserts.tearDown(self)

    def key(self):
        return scene_key(self.p.get_scene())

    def check(self, q, all_contacts=True):
        res = self.p.check(q, all_contacts)
        self.assert_code(res, ErrorCodes.SUCCESS)
        return res

    def assert_free(self, q):
        res = self.check(q)
        self.assertTrue(res.valid, pairs(res))

    def find(self, items, name):
        found = [x for x in items if x.name == name]
        self.assertEqual(len(found), 1, '%r: %s' % (name, [x.name for x in items]))
        return found[0]

    # --- get_scene ------------------------------------------------------------------------
    def test_get_scene(self):
        s = self.initial
        self.assertEqual(s.name, 'panda_two')
        self.assertEqual([r.name for r in s.robots], ['panda0', 'panda1'])
        for r, x in zip(s.robots, (0.4, -0.4)):
            self.assertEqual(r.model, 'panda_vamp')
            self.assertEqual(len(r.joint_names), 7)
            self.assertEqual([j.split('/')[-1] for j in r.joint_names],
                             ['panda_joint%d' % i for i in range(1, 8)])
            self.assertEqual(len(r.lower_limits), 7)
            self.assertEqual(len(r.upper_limits), 7)
            self.assertAlmostEqual(r.upper_limits[3], 0.0873, places=4)
            self.assertAlmostEqual(r.lower_limits[0], -2.9671, places=4)
            self.assertAlmostEqual(r.base.position.x, x, places=6)
            self.assertAlmostEqual(r.base.position.z, 0.1, places=6)
        self.assertAlmostEqual(abs(s.robots[0].base.orientation.z), 1.0, places=6)
        self.assertEqual(sorted(o.name for o in s.obstacles),
                         ['table_segment_%d' % i for i in range(7)])
        t0 = self.find(s.obstacles, 'table_segment_0')
        self.assertEqual(t0.shape.type, SolidPrimitive.BOX)
        np.testing.assert_allclose(t0.shape.dimensions, [0.6, 2.0, 0.1], atol=1e-6)
        np.testing.assert_allclose(pose_tuple(t0.pose), (0, 0, 0.05, 0, 0, 0, 1), atol=1e-6)
        self.assertEqual(list(s.attachments), [])
        self.assertEqual(sorted(s.pose_names), sorted(POSES))

    # --- obstacles ------------------------------------------------------------------------
    def test_obstacle_add_move_remove(self):
        self.assert_free(READY)
        probe = obstacle('probe', SolidPrimitive.SPHERE, [0.03], ON_PANDA0_BASE)
        self.assert_code(self.p.add_obstacle(obstacle=probe), ErrorCodes.SUCCESS)
        got = self.find(self.p.get_scene().obstacles, 'probe')
        self.assertEqual(got.shape.type, SolidPrimitive.SPHERE)
        np.testing.assert_allclose(got.shape.dimensions, [0.03], atol=1e-9)
        np.testing.assert_allclose(pose_tuple(got.pose), pose_tuple(probe.pose), atol=1e-9)
        res = self.check(READY)
        self.assertFalse(res.valid, 'an obstacle in panda0\'s base sphere, yet READY is free')
        self.assertTrue(any(c.kind == 'env' and 'probe' in (c.first, c.second)
                            and (c.first + c.second).count('panda0/') for c in res.contacts),
                        pairs(res))
        # Moved out of reach: free again; moved back: collides again.
        self.assert_code(self.p.move_obstacle(name='probe', pose=pose(*FAR_AWAY)),
                         ErrorCodes.SUCCESS)
        got = self.find(self.p.get_scene().obstacles, 'probe')
        np.testing.assert_allclose(pose_tuple(got.pose), pose_tuple(pose(*FAR_AWAY)), atol=1e-9)
        self.assert_free(READY)
        self.assert_code(self.p.move_obstacle(name='probe', pose=pose(*ON_PANDA0_BASE)),
                         ErrorCodes.SUCCESS)
        self.assertFalse(self.check(READY).valid)
        self.assert_code(self.p.remove_obstacle(name='probe'), ErrorCodes.SUCCESS)
        self.assertEqual(self.key(), scene_key(self.initial))
        self.assert_free(READY)

    def test_obstacle_on_a_moving_link(self):
        """A small box on one of the arms' spheres at READY (found through ~get_state_markers):
        READY collides, unless that robot-obstacle pair is disabled."""
        spheres = self.p.spheres(READY)
        self.assertGreater(len(spheres), 20, 'too few spheres in the state markers')
        # The sphere nearest the middle of the table: a hand or forearm sphere.
        centre, radius = min(spheres, key=lambda s: np.linalg.norm(s[0] - [0.0, 0.0, 0.4]))
        self.assert_code(self.p.add_obstacle(obstacle=box('probe_box', centre, [0.02] * 3)),
                         ErrorCodes.SUCCESS)
        res = self.check(READY)
        self.assertFalse(res.valid)
        self.assertIn('env', kinds(res))
        self.assertTrue(any('probe_box' in (c.first, c.second) for c in res.contacts), pairs(res))
        # Only the robot it touches sees it: without that robot-obstacle pair, READY is free.
        part = [c.first if c.second == 'probe_box' else c.second for c in res.contacts
                if 'probe_box' in (c.first, c.second)][0]
        robot = part.split('/')[0]
        self.assertIn(robot, ('panda0', 'panda1'), part)
        self.assert_code(self.p.set_collision_pair(first=robot, second='probe_box',
                                                   enabled=False), ErrorCodes.SUCCESS)
        self.assert_free(READY)
        self.assert_code(self.p.set_collision_pair(first=robot, second='probe_box',
                                                   enabled=True), ErrorCodes.SUCCESS)
        self.assertFalse(self.check(READY).valid)
        self.assert_code(self.p.remove_obstacle(name='probe_box'), ErrorCodes.SUCCESS)
        self.assert_free(READY)

    def test_each_shape(self):
        shapes = [
            ('s_box', SolidPrimitive.BOX, [0.05, 0.06, 0.07]),
            ('s_sphere', SolidPrimitive.SPHERE, [0.04]),
            ('s_cylinder', SolidPrimitive.CYLINDER, [0.1, 0.03]),
            ('s_capsule', CAPSULE, [0.1, 0.03]),
        ]
        # Turned 90 degrees about x: the pose's orientation is kept as given.
        c = math.sqrt(0.5)
        where = pose(*ON_PANDA0_BASE, qx=c, qw=c)
        for name, kind, dims in shapes:
            with self.soft(shape=name):
                self.assert_code(self.p.add_obstacle(obstacle=obstacle(name, kind, dims, where)),
                                 ErrorCodes.SUCCESS)
                got = self.find(self.p.get_scene().obstacles, name)
                self.assertEqual(got.shape.type, kind)
                np.testing.assert_allclose(got.shape.dimensions, dims, atol=1e-9)
                np.testing.assert_allclose(pose_tuple(got.pose), pose_tuple(where), atol=1e-6)
                res = self.check(READY)
                self.assertFalse(res.valid, name)
                self.assertTrue(any(name in (x.first, x.second) for x in res.contacts),
                                pairs(res))
                self.assert_code(self.p.remove_obstacle(name=name), ErrorCodes.SUCCESS)
                self.assert_free(READY)
        self.assertEqual(self.key(), scene_key(self.initial))

    @staticmethod
    def marks_far_away(msg):
        """Whether a scene_markers message shows the 'marked' box (a 0.1 m cube at FAR_AWAY)."""
        return any(m.ns == 'obstacles' and m.type == Marker.CUBE and
                   abs(m.scale.x - 0.1) < 1e-9 and
                   all(abs(a - b) < 1e-9 for a, b in zip(
                       (m.pose.position.x, m.pose.position.y, m.pose.position.z), FAR_AWAY))
                   for m in msg.markers)

    def test_scene_markers_republished(self):
        # By what they show, not by when they arrive: a message sent before a change may still
        # be on its way after it. (Messages of one topic come in order.)
        wait_for(lambda: self.marker_msgs, 10.0, 'the latched %s/scene_markers' % NODE)
        self.assertFalse(self.marks_far_away(self.marker_msgs[-1][1]), 'the box before its add')
        self.assert_code(self.p.add_obstacle(obstacle=box('marked', FAR_AWAY, [0.1] * 3)),
                         ErrorCodes.SUCCESS)
        try:
            wait_for(lambda: any(self.marks_far_away(m) for _, m in self.marker_msgs), 30.0,
                     'scene_markers showing the box added')
        finally:
            seen = len(self.marker_msgs)
            self.assert_code(self.p.remove_obstacle(name='marked'), ErrorCodes.SUCCESS)
        # Removed: a later message without it.
        wait_for(lambda: any(not self.marks_far_away(m) for _, m in self.marker_msgs[seen:]),
                 30.0, 'scene_markers without the box removed')

    # --- collision pairs ------------------------------------------------------------------
    def test_collision_pair_robot_obstacle(self):
        self.assert_code(self.p.add_obstacle(
            obstacle=obstacle('probe', SolidPrimitive.SPHERE, [0.03], ON_PANDA0_BASE)),
            ErrorCodes.SUCCESS)
        self.assertFalse(self.check(READY).valid)
        self.assert_code(self.p.set_collision_pair(first='panda0', second='probe', enabled=False),
                         ErrorCodes.SUCCESS)
        self.assert_free(READY)
        self.assert_code(self.p.set_collision_pair(first='panda0', second='probe', enabled=True),
                         ErrorCodes.SUCCESS)
        self.assertFalse(self.check(READY).valid)
        self.assert_code(self.p.remove_obstacle(name='probe'), ErrorCodes.SUCCESS)
        self.assert_free(READY)

    def test_collision_pair_robot_robot_and_links(self):
        res = self.check(ARMS_IN_EACH_OTHER)
        self.assertIn('robot', kinds(res))
        robot_pairs = [(c.first, c.second) for c in res.contacts if c.kind == 'robot']
        try:
            self.assert_code(self.p.set_collision_pair(first='panda0', second='panda1',
                                                       enabled=False), ErrorCodes.SUCCESS)
            self.assertNotIn('robot', kinds(self.check(ARMS_IN_EACH_OTHER)))
        finally:
            self.assert_code(self.p.set_collision_pair(first='panda0', second='panda1',
                                                       enabled=True), ErrorCodes.SUCCESS)
        self.assertEqual(pairs(self.check(ARMS_IN_EACH_OTHER)), pairs(res))
        a, b = robot_pairs[0]
        try:
            self.assert_code(self.p.set_collision_pair(first=a, second=b, enabled=False),
                             ErrorCodes.SUCCESS)
            now = self.check(ARMS_IN_EACH_OTHER)
            self.assertNotIn((a, b), [(c.first, c.second) for c in now.contacts])
            self.assertNotIn((b, a), [(c.first, c.second) for c in now.contacts])
        finally:
            self.assert_code(self.p.set_collision_pair(first=a, second=b, enabled=True),
                             ErrorCodes.SUCCESS)
        self.assertEqual(pairs(self.check(ARMS_IN_EACH_OTHER)), pairs(res))

    # --- bases ----------------------------------------------------------------------------
    def wait_tf(self, frame, x, y, z, timeout=5.0):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with self.tf_lock:
                t = self.tf.get(frame)
            if t is not None:
                v = t.transform.translation
                if abs(v.x - x) < 1e-6 and abs(v.y - y) < 1e-6 and abs(v.z - z) < 1e-6:
                    return t
            time.sleep(0.05)
        self.fail('/tf_static %s never at (%g, %g, %g); last %s' % (frame, x, y, z,
                                                                     self.tf.get(frame)))

    def test_set_base(self):
        original = self.initial.robots[1].base
        ox, oy, oz = original.position.x, original.position.y, original.position.z
        self.wait_tf('panda1/base', ox, oy, oz)
        before = self.p.spheres(READY)
        moved = Pose(position=type(original.position)(ox, oy + 0.3, oz),
                     orientation=original.orientation)
        self.assert_code(self.p.set_base(robot='panda1', pose=moved), ErrorCodes.SUCCESS)
        scene = self.p.get_scene()
        np.testing.assert_allclose(pose_tuple(scene.robots[1].base), pose_tuple(moved), atol=1e-6)
        np.testing.assert_allclose(pose_tuple(scene.robots[0].base),
                                   pose_tuple(self.initial.robots[0].base), atol=1e-6)
        self.wait_tf('panda1/base', ox, oy + 0.3, oz)
        # panda1's spheres moved by exactly the offset, panda0's stayed.
        after = self.p.spheres(READY)
        self.assertEqual(len(after), len(before))
        shift = np.array([0.0, 0.3, 0.0])
        same = shifted = 0
        for c, r in after:
            if any(abs(r - r0) < 1e-6 and np.linalg.norm(c - c0) < 1e-4 for c0, r0 in before):
                same += 1
            elif any(abs(r - r0) < 1e-6 and np.linalg.norm(c - c0 - shift) < 1e-4
                     for c0, r0 in before):
                shifted += 1
            else:
                self.fail('sphere at %s (r %g) is neither where it was nor shifted' % (c, r))
        self.assertGreater(same, 0)
        self.assertEqual(shifted, same, 'both arms have the same spheres: %d moved, %d stayed'
                         % (shifted, same))
        # panda1's base right beside panda0's: the two robots collide whatever the joints.
        beside = Pose(position=type(original.position)(0.35, 0.0, oz),
                      orientation=original.orientation)
        self.assert_code(self.p.set_base(robot='panda1', pose=beside), ErrorCodes.SUCCESS)
        res = self.check(READY)
        self.assertFalse(res.valid)
        self.assertIn('robot', kinds(res), pairs(res))
        # Back where it was: as before.
        self.assert_code(self.p.set_base(robot='panda1', pose=original), ErrorCodes.SUCCESS)
        self.wait_tf('panda1/base', ox, oy, oz)
        self.assert_free(READY)
        self.assertEqual(self.key(), scene_key(self.initial))

    # --- attachments ----------------------------------------------------------------------
    def test_attach_detach(self):
        # A small ball between the fingers: attached, shown, harmless.
        tiny = attached('tiny', 0.02, (0.0, 0.0, 0.1))
        self.assert_code(self.p.attach_object(object=tiny), ErrorCodes.SUCCESS)
        got = self.find(self.p.get_scene().attachments, 'tiny')
        self.assertEqual((got.robot, got.link), ('panda0', 'panda_hand'))
        self.assertEqual(got.shape.type, SolidPrimitive.SPHERE)
        np.testing.assert_allclose(got.shape.dimensions, [0.02], atol=1e-9)
        np.testing.assert_allclose(pose_tuple(got.pose), pose_tuple(tiny.pose), atol=1e-9)
        self.assert_free(READY)
        self.assert_code(self.p.detach_object(name='tiny'), ErrorCodes.SUCCESS)
        self.assertEqual(self.key(), scene_key(self.initial))
        # A ball of 0.5 m around panda0's hand, allowed to touch all of panda0: it reaches
        # into panda1.
        big = attached('big', 0.5, allowed=PANDA_LINKS)
        self.assert_code(self.p.attach_object(object=big), ErrorCodes.SUCCESS)
        res = self.check(READY)
        self.assertFalse(res.valid)
        self.assertTrue(any(c.kind == 'robot' and 'attachment:big' in (c.first, c.second)
                            and 'panda1/' in c.first + c.second for c in res.contacts),
                        pairs(res))
        self.assertFalse(any(c.kind == 'self' for c in res.contacts), pairs(res))
        self.assert_code(self.p.detach_object(name='big'), ErrorCodes.SUCCESS)
        self.assert_free(READY)
        self.assertEqual(self.key(), scene_key(self.initial))

    def test_allow_contacts(self):
        # A 6 cm ball at the flange touches panda0's own wrist links.
        mid = attached('mid', 0.06)
        self.assert_code(self.p.attach_object(object=mid), ErrorCodes.SUCCESS)
        try:
            res = self.check(READY)
            self.assertFalse(res.valid)
            self.assertEqual(kinds(res), {'self'}, pairs(res))
            links = set()
            for c in res.contacts:
                self.assertIn('attachment:mid', (c.first, c.second), pairs(res))
                other = c.second if c.first == 'attachment:mid' else c.first
                self.assertTrue(other.startswith('panda0/'), other)
                links.add(other.split('/', 1)[1])
            links = sorted(links)
            self.assert_code(self.p.allow_contacts(attachment='mid', links=links, allowed=True),
                             ErrorCodes.SUCCESS)
            self.assert_free(READY)
            got = self.find(self.p.get_scene().attachments, 'mid')
            self.assertTrue(set(links) <= set(got.allowed_contacts), got.allowed_contacts)
            self.assert_code(self.p.allow_contacts(attachment='mid', links=links, allowed=False),
                             ErrorCodes.SUCCESS)
            self.assertEqual(pairs(self.check(READY)), pairs(res))
        finally:
            self.assert_code(self.p.detach_object(name='mid'), ErrorCodes.SUCCESS)
        self.assert_free(READY)

    # --- refusals -------------------------------------------------------------------------
    def assert_refusal(self, call, code, *substrings, any_of=None):
        """A refused change: code, message naming the field, scene unchanged, and ~check_state
        answering as before (a subtest: a failure is reported and the test goes on)."""
        with self.soft(refused=code, names=substrings or any_of):
            return self._assert_refusal(call, code, *substrings, any_of=any_of)

    def _assert_refusal(self, call, code, *substrings, any_of=None):
        before = self.key()
        checks = [pairs(self.check(q)) for q in (READY, ARMS_IN_EACH_OTHER)]
        res = call()
        self.assert_code(res, code, *substrings)
        if any_of:
            self.assert_names_any(res.message, any_of)
        self.assertEqual(self.key(), before, 'a refused change changed the scene')
        self.assertEqual([pairs(self.check(q)) for q in (READY, ARMS_IN_EACH_OTHER)], checks)
        return res

    def test_refused_obstacles(self):
        add = self.p.add_obstacle
        nan, inf = math.nan, math.inf
        self.assert_refusal(lambda: add(obstacle=box('table_segment_0', FAR_AWAY, [0.1] * 3)),
                            INVALID_REQUEST, 'table_segment_0')
        self.assert_refusal(lambda: add(obstacle=box('', FAR_AWAY, [0.1] * 3)),
                            INVALID_REQUEST, 'name')
        for dims in ([0.1, 0.1], [0.1, 0.1, 0.1, 0.1], [0.1, -0.1, 0.1], [0.1, nan, 0.1],
                     [0.1, inf, 0.1], [0.0, 0.1, 0.1]):
            with self.soft(box=dims):
                self.assert_refusal(lambda: add(obstacle=box('bad', FAR_AWAY, dims)),
                                    INVALID_REQUEST, 'dimensions')
        for kind, dims in ((SolidPrimitive.SPHERE, []), (SolidPrimitive.SPHERE, [-0.1]),
                           (SolidPrimitive.SPHERE, [nan]), (SolidPrimitive.CYLINDER, [0.2]),
                           (SolidPrimitive.CYLINDER, [0.2, -0.1]), (CAPSULE, [0.2]),
                           (CAPSULE, [nan, 0.1])):
            with self.soft(kind=kind, dims=dims):
                self.assert_refusal(lambda: add(obstacle=obstacle('bad', kind, dims, FAR_AWAY)),
                                    INVALID_REQUEST, 'dimensions')
        self.assert_refusal(lambda: add(obstacle=obstacle('bad', 42, [0.1], FAR_AWAY)),
                            INVALID_REQUEST, 'type')
        for where in (pose(nan, 0, 1), pose(0, inf, 1), pose(0, 0, 1, qw=nan),
                      pose(0, 0, 1, qw=0.0)):
            with self.soft(pose=pose_tuple(where)):
                self.assert_refusal(lambda: add(obstacle=box('bad', where, [0.1] * 3)),
                                    INVALID_REQUEST, any_of=['pose', 'orientation', 'position'])
        move = self.p.move_obstacle
        self.assert_refusal(lambda: move(name='ghost', pose=pose(*FAR_AWAY)), UNKNOWN, 'ghost')
        for where in (pose(nan, 0, 1), pose(0, 0, 1, qw=0.0)):
            self.assert_refusal(lambda: move(name='table_segment_0', pose=where),
                                INVALID_REQUEST, any_of=['pose', 'orientation', 'position'])
        self.assert_refusal(lambda: self.p.remove_obstacle(name='ghost'), UNKNOWN, 'ghost')

    def test_refused_bases(self):
        base = self.initial.robots[1].base
        self.assert_refusal(lambda: self.p.set_base(robot='panda7', pose=base), UNKNOWN,
                            'panda7')
        for where in (pose(math.nan, 0, 0.1), pose(0, 0, 0.1, qz=math.inf), pose(0, 0, 0.1, qw=0)):
            self.assert_refusal(lambda: self.p.set_base(robot='panda1', pose=where),
                                INVALID_REQUEST, any_of=['pose', 'orientation', 'position'])

    def test_refused_attachments(self):
        attach = self.p.attach_object
        self.assert_refusal(lambda: attach(object=attached('a', 0.02, robot='panda7')), UNKNOWN,
                            'panda7')
        self.assert_refusal(lambda: attach(object=attached('a', 0.02, link='panda_link99')),
                            UNKNOWN, 'panda_link99')
        self.assert_refusal(lambda: attach(object=attached('a', 0.02, allowed=['panda_link42'])),
                            UNKNOWN, 'panda_link42')
        self.assert_refusal(lambda: attach(object=attached('a', -0.02)), INVALID_REQUEST,
                            'dimensions')
        # A 3 m x 3 m plate would need a sphere cover of 90,000 spheres.
        plate = attached('a', 0.02)
        plate.shape = SolidPrimitive(type=SolidPrimitive.BOX, dimensions=[3.0, 3.0, 0.01])
        self.assert_refusal(lambda: attach(object=plate), INVALID_REQUEST, 'too large')
        bad = attached('a', 0.02)
        bad.pose.position.x = math.nan
        self.assert_refusal(lambda: attach(object=bad), INVALID_REQUEST,
                            any_of=['pose', 'position'])
        self.assert_refusal(lambda: self.p.detach_object(name='ghost'), UNKNOWN, 'ghost')
        self.assert_refusal(lambda: self.p.allow_contacts(attachment='ghost',
                                                          links=['panda_link7'], allowed=True),
                            UNKNOWN, 'ghost')
        # With one attachment in place: a second of the same name, and an unknown link.
        self.assert_code(attach(object=attached('dup', 0.02, (0.0, 0.0, 0.1))),
                         ErrorCodes.SUCCESS)
        try:
            self.assert_refusal(lambda: attach(object=attached('dup', 0.02, (0.0, 0.0, 0.1))),
                                INVALID_REQUEST, 'dup')
            self.assert_refusal(lambda: self.p.allow_contacts(attachment='dup',
                                                              links=['panda_link42'],
                                                              allowed=True),
                                UNKNOWN, 'panda_link42')
        finally:
            self.assert_code(self.p.detach_object(name='dup'), ErrorCodes.SUCCESS)

    def test_refused_extreme_values_and_names(self):
        # Float32 resolves metres at 1e8 m: positions and sizes beyond 1e4 m are refused.
        add = self.p.add_obstacle
        for where in (pose(2e4, 0, 1), pose(3e7 + 0.2207, 0, 0.5)):
            with self.soft(where=pose_tuple(where)):
                self.assert_refusal(lambda: add(obstacle=box('far', where, [0.1] * 3)),
                                    INVALID_REQUEST, '1e4')
        self.assert_refusal(
            lambda: add(obstacle=obstacle('huge', SolidPrimitive.SPHERE, [3e7], FAR_AWAY)),
            INVALID_REQUEST, 'radius', '1e4')
        self.assert_refusal(lambda: self.p.set_base(robot='panda1', pose=pose(1e8 + 3.9, 0, 0.1)),
                            INVALID_REQUEST, '1e4')
        # Names that would mean two things.
        for name in ('panda1', 'panda0/panda_hand', 'attachment:x', 'n' * 300):
            with self.soft(name=name[:20]):
                self.assert_refusal(lambda: add(obstacle=box(name, FAR_AWAY, [0.1] * 3)),
                                    INVALID_REQUEST, 'name')
                self.assert_refusal(lambda: self.p.attach_object(object=attached(name, 0.02)),
                                    INVALID_REQUEST, 'name')
        # A 70 m plate: refused from its dimensions (its cover would need 49 million spheres).
        plate = attached('a', 0.02)
        plate.shape = SolidPrimitive(type=SolidPrimitive.BOX, dimensions=[70.0, 70.0, 0.01])
        self.assert_refusal(lambda: self.p.attach_object(object=plate), INVALID_REQUEST,
                            'too large')
        res = self.p.get_state_markers(state=JointState(position=READY), ns='n' * 1000000)
        self.assert_code(res, INVALID_REQUEST, 'ns')
        self.assertEqual(len(res.markers.markers), 0)

    def test_overflowing_quaternion(self):
        # (1e200, 1e200, 0, 0): its norm overflows, its rotation is 180 deg about (1, 1, 0).
        base = self.initial.robots[1].base
        where = pose(base.position.x, base.position.y, base.position.z, qx=1e200, qy=1e200,
                     qz=0.0, qw=0.0)
        self.assert_code(self.p.set_base(robot='panda1', pose=where), ErrorCodes.SUCCESS)
        try:
            o = self.p.get_scene().robots[1].base.orientation
            np.testing.assert_allclose(np.abs([o.x, o.y, o.z, o.w]),
                                       [math.sqrt(0.5), math.sqrt(0.5), 0, 0], atol=1e-9)
        finally:
            self.assert_code(self.p.set_base(robot='panda1', pose=base), ErrorCodes.SUCCESS)

    def test_refused_collision_pairs(self):
        pair = self.p.set_collision_pair
        self.assert_refusal(lambda: pair(first='panda0', second='ghost', enabled=False), UNKNOWN,
                            'ghost')
        self.assert_refusal(lambda: pair(first='panda7', second='panda1', enabled=False),
                            UNKNOWN, 'panda7')
        self.assert_refusal(lambda: pair(first='panda0/panda_link42', second='panda1/panda_link1',
                                         enabled=False), UNKNOWN, 'panda_link42')

    def test_refused_pairs_and_contacts_say_why(self):
        pair = self.p.set_collision_pair
        # The same part twice: said in the request's terms, not the core's ("robot pair: needs
        # two different robot indices", "scene: link_b").
        for part in ('panda0', 'panda0/panda_hand'):
            with self.soft(part=part):
                res = self.assert_refusal(lambda: pair(first=part, second=part, enabled=False),
                                          INVALID_REQUEST, 'second', 'same as first')
                for leak in ('scene:', 'index', 'link_b', 'robot pair'):
                    self.assertNotIn(leak, res.message)
        self.assert_code(self.p.attach_object(object=attached('held', 0.02, (0.0, 0.0, 0.1))),
                         ErrorCodes.SUCCESS)
        try:
            # Contact with the link an object hangs on is always allowed: refused, with why.
            self.assert_refusal(lambda: self.p.allow_contacts(
                attachment='held', links=['panda_link7', 'panda_hand'], allowed=False),
                INVALID_REQUEST, 'links[1]', 'panda_hand', 'always allowed')
            # An attached object is not an obstacle: the message points to detach_object.
            self.assert_refusal(lambda: self.p.remove_obstacle(name='held'), UNKNOWN,
                                'held', 'attached object', 'detach_object')
            self.assert_refusal(lambda: self.p.move_obstacle(name='held', pose=pose(*FAR_AWAY)),
                                UNKNOWN, 'held', 'attached object')
        finally:
            self.assert_code(self.p.detach_object(name='held'), ErrorCodes.SUCCESS)

    def test_get_scene_reports_collision_pairs(self):
        self.assertEqual(list(self.initial.collision_pairs), [])
        self.assert_code(self.p.add_obstacle(
            obstacle=obstacle('probe', SolidPrimitive.SPHERE, [0.03], FAR_AWAY)),
            ErrorCodes.SUCCESS)
        changes = [('panda0', 'panda1', False),
                   ('panda0/panda_link1', 'panda0/panda_link2', True),   # off in the SRDF
                   ('panda1/panda_hand', 'panda0/panda_link8', False),
                   ('panda1', 'probe', False)]
        try:
            for first, second, enabled in changes:
                self.assert_code(pair_call(self.p, first, second, enabled), ErrorCodes.SUCCESS)
            got = [(c.first, c.second, c.enabled) for c in self.p.get_scene().collision_pairs]
            self.assertEqual(got, [('panda0', 'panda1', False),
                                   ('panda0/panda_link1', 'panda0/panda_link2', True),
                                   ('panda0/panda_link8', 'panda1/panda_hand', False),
                                   ('panda1', 'probe', False)])
            # Undone through the same list (inverted): back to the defaults.
            for first, second, enabled in got:
                self.assert_code(pair_call(self.p, first, second, not enabled),
                                 ErrorCodes.SUCCESS)
            self.assertEqual(list(self.p.get_scene().collision_pairs), [])
            # A removed obstacle takes its filters with it.
            self.assert_code(pair_call(self.p, 'panda0', 'probe', False), ErrorCodes.SUCCESS)
            self.assertEqual(len(self.p.get_scene().collision_pairs), 1)
        finally:
            self.assert_code(self.p.remove_obstacle(name='probe'), ErrorCodes.SUCCESS)
        self.assertEqual(list(self.p.get_scene().collision_pairs), [])

    def test_poses_come_back_as_set(self):
        # get_scene's poses fed back change nothing, bit for bit, however often; a pose a client
        # set comes back as it was applied (normalized, its quaternion's sign kept).
        for _ in range(3):
            scene = self.p.get_scene()
            for r in scene.robots:
                self.assert_code(self.p.set_base(robot=r.name, pose=r.base), ErrorCodes.SUCCESS,
                                 'already')
            for o in scene.obstacles:
                self.assert_code(self.p.move_obstacle(name=o.name, pose=o.pose),
                                 ErrorCodes.SUCCESS, 'already')
            self.assertEqual(exact(self.p.get_scene()), exact(scene))
        base = self.initial.robots[1].base
        # w < 0: a matrix -> quaternion conversion would flip its sign.
        turned = pose(base.position.x + 1e-3, base.position.y, base.position.z, qx=-0.5,
                      qy=-0.5, qz=0.5, qw=-0.5)
        try:
            self.assert_code(self.p.set_base(robot='panda1', pose=turned), ErrorCodes.SUCCESS,
                             'moved')
            got = self.p.get_scene().robots[1].base
            self.assertEqual(exact_pose(got), exact_pose(turned))
            spheres = self.p.spheres(READY)
            for _ in range(3):
                self.assert_code(self.p.set_base(robot='panda1', pose=got), ErrorCodes.SUCCESS,
                                 'already')
                self.assertEqual(exact_pose(self.p.get_scene().robots[1].base), exact_pose(got))
            self.assertEqual(spheres_key(self.p.spheres(READY)), spheres_key(spheres))
            # Unnormalized: comes back normalized, sign kept.
            self.assert_code(self.p.set_base(robot='panda1', pose=pose(
                base.position.x, base.position.y, base.position.z, qx=0.0, qy=0.0, qz=0.0,
                qw=-2.0)), ErrorCodes.SUCCESS)
            self.assertEqual(exact_pose(self.p.get_scene().robots[1].base)[3:], (0, 0, 0, -1))
        finally:
            self.assert_code(self.p.set_base(robot='panda1', pose=base), ErrorCodes.SUCCESS)
        self.assertEqual(exact(self.p.get_scene()), exact(self.initial))

    def test_zz_alive(self):
        self.assertTrue(self.p.alive())
        self.assert_free(READY)
        self.assertEqual(self.key(), scene_key(self.initial))


if __name__ == '__main__':
    rospy.init_node('scene_services_test', anonymous=True)
    rostest.rosrun(PKG, 'scene_services', SceneServicesTest)
