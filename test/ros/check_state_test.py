#!/usr/bin/python3
"""rostest for armada_planner's ~check_state service on the panda_two scene."""
import math
import os
import random
import unittest

import rosnode
import rospkg
import rospy
import rostest
import yaml
from sensor_msgs.msg import JointState
from tf2_msgs.msg import TFMessage

from armada.msg import ErrorCodes
from armada.srv import CheckState, CheckStateRequest, GetScene

PKG = 'armada'
SERVICE = '/armada_planner/check_state'
PADDED = '/armada_planner_padded'  # the same scene with ~padding 0.05
ROBOTS = ['panda0', 'panda1']
JOINTS = ['panda_joint%d' % i for i in range(1, 8)]
NAMES = ['%s/%s' % (r, j) for r in ROBOTS for j in JOINTS]
KINDS = {'self', 'env', 'robot'}

# Both arms stretched forward at shoulder height: the bases face each other 0.8 m apart, so the
# forearms and hands overlap above the middle of the table.
REACH = [0.0, 1.2, 0.0, -0.3, 0.0, 1.5, 0.0]
ARMS_IN_EACH_OTHER = REACH + REACH
# panda1 leaning forward with the forearm pointing straight down: hand below the table top.
DOWN = [0.0, 1.7, 0.0, -1.5, 0.0, 1.0, 0.0]


def load_poses():
    path = os.path.join(rospkg.RosPack().get_path(PKG), 'config', 'poses', 'panda_two.yaml')
    with open(path) as f:
        doc = yaml.safe_load(f)
    assert doc['robot_order'] == ROBOTS, doc['robot_order']
    return {name: [v for arm in arms for v in arm] for name, arms in doc['poses'].items()}


POSES = load_poses()
READY = POSES['ready']
ARM_IN_TABLE = READY[:7] + DOWN


def positional(q):
    return JointState(position=list(q))


def named(q, seed=0):
    pairs = list(zip(NAMES, q))
    random.Random(seed).shuffle(pairs)
    return JointState(name=[n for n, _ in pairs], position=[v for _, v in pairs])


class CheckStateTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.wait_for_service(SERVICE, timeout=60.0)
        cls.srv = rospy.ServiceProxy(SERVICE, CheckState)

    def call(self, state, all_contacts=False):
        return self.srv(CheckStateRequest(state=state, all_contacts=all_contacts))

    def assert_code(self, res, code):
        self.assertEqual(res.error_code.val, code, res.message)
        if code != ErrorCodes.SUCCESS:
            self.assertFalse(res.valid)
            self.assertTrue(res.message, 'an error must come with a message')

    def assert_colliding(self, q, expected_kind):
        first = self.call(positional(q))
        self.assert_code(first, ErrorCodes.SUCCESS)
        self.assertFalse(first.valid, first.message)
        self.assertGreater(len(first.contacts), 0)
        every = self.call(positional(q), all_contacts=True)
        self.assert_code(every, ErrorCodes.SUCCESS)
        self.assertFalse(every.valid)
        self.assertGreaterEqual(len(every.contacts), len(first.contacts))
        for c in list(first.contacts) + list(every.contacts):
            self.assertIn(c.kind, KINDS, c)
            self.assertTrue(c.first and c.second, c)
        self.assertIn(expected_kind, {c.kind for c in every.contacts},
                      [(c.kind, c.first, c.second) for c in every.contacts])

    def test_ready_is_valid(self):
        self.assertEqual(len(READY), 14)
        for all_contacts in (False, True):
            res = self.call(positional(READY), all_contacts)
            self.assert_code(res, ErrorCodes.SUCCESS)
            self.assertTrue(res.valid, res.message)
            self.assertEqual(len(res.contacts), 0)

    def test_arms_in_each_other(self):
        self.assert_colliding(ARMS_IN_EACH_OTHER, 'robot')

    def test_arm_in_table(self):
        self.assert_colliding(ARM_IN_TABLE, 'env')

    def test_wrong_length(self):
        for q in ([], READY[:13], READY + [0.0]):
            self.assert_code(self.call(positional(q)), ErrorCodes.INVALID_ROBOT_STATE)
        state = named(READY)
        state.position.pop()
        self.assert_code(self.call(state), ErrorCodes.INVALID_ROBOT_STATE)
        state = named(READY)
        del state.name[3]
        del state.position[3]
        self.assert_code(self.call(state), ErrorCodes.INVALID_ROBOT_STATE)

    def test_nan(self):
        for bad in (float('nan'), float('inf')):
            q = list(READY)
            q[9] = bad
            self.assert_code(self.call(positional(q)), ErrorCodes.INVALID_ROBOT_STATE)
            self.assert_code(self.call(named(q, seed=3)), ErrorCodes.INVALID_ROBOT_STATE)

    def test_outside_limits(self):
        q = list(READY)
        q[3] = 1.0  # panda0/panda_joint4 must be negative
        res = self.call(positional(q))
        self.assert_code(res, ErrorCodes.INVALID_ROBOT_STATE)
        self.assertIn('panda0/panda_joint4', res.message)

    def test_named_shuffled_matches_positional(self):
        for q in (READY, ARMS_IN_EACH_OTHER, ARM_IN_TABLE, POSES['mirror']):
            for all_contacts in (False, True):
                want = self.call(positional(q), all_contacts)
                for seed in (1, 2):
                    got = self.call(named(q, seed), all_contacts)
                    self.assertEqual(got.error_code.val, want.error_code.val, got.message)
                    self.assertEqual(got.valid, want.valid)
                    self.assertEqual([(c.kind, c.first, c.second) for c in got.contacts],
                                     [(c.kind, c.first, c.second) for c in want.contacts])

    def test_unknown_names(self):
        for i, bad in ((0, 'panda7/panda_joint1'), (5, 'panda0/panda_joint9'),
                       (9, 'panda_joint3'), (13, 'panda1/panda_finger_joint1')):
            state = JointState(name=list(NAMES), position=list(READY))
            state.name[i] = bad
            res = self.call(state)
            self.assert_code(res, ErrorCodes.INVALID_ROBOT_OR_JOINT)
            self.assertIn(bad, res.message)

    def test_duplicate_name(self):
        state = JointState(name=list(NAMES), position=list(READY))
        state.name[1] = state.name[0]
        self.assert_code(self.call(state), ErrorCodes.INVALID_ROBOT_STATE)

    def test_static_base_transforms(self):
        msg = rospy.wait_for_message('/tf_static', TFMessage, timeout=10.0)
        frames = {t.child_frame_id: t for t in msg.transforms}
        for robot, x in (('panda0', 0.4), ('panda1', -0.4)):
            t = frames['%s/base' % robot]
            self.assertEqual(t.header.frame_id, 'world')
            self.assertAlmostEqual(t.transform.translation.x, x, places=6)
            self.assertAlmostEqual(t.transform.translation.z, 0.1, places=6)
        # panda0 is turned half a turn about z.
        self.assertAlmostEqual(abs(frames['panda0/base'].transform.rotation.z), 1.0, places=6)

    def test_padding(self):
        # 5 cm of padding: the ready pose's bases stand closer than that to the table (and the
        # hands come within twice that of each other), and get_scene says what is in force.
        rospy.wait_for_service(PADDED + '/check_state', timeout=60.0)
        padded = rospy.ServiceProxy(PADDED + '/check_state', CheckState)
        res = padded(CheckStateRequest(state=positional(READY), all_contacts=True))
        self.assert_code(res, ErrorCodes.SUCCESS)
        self.assertFalse(res.valid)
        pairs = {(c.kind, c.first, c.second) for c in res.contacts}
        self.assertIn(('env', 'panda0/panda_link0', 'table_segment_0'), pairs)
        self.assertIn('robot', {c.kind for c in res.contacts})
        self.assertNotIn('self', {c.kind for c in res.contacts})
        self.assertTrue(self.call(positional(READY)).valid)
        for node, padding in (('/armada_planner', 0.0), (PADDED, 0.05)):
            rospy.wait_for_service(node + '/get_scene', timeout=60.0)
            scene = rospy.ServiceProxy(node + '/get_scene', GetScene)()
            self.assertEqual(scene.padding, padding)

    def test_zz_alive_after_bad_requests(self):
        bad = [positional([]), positional([math.nan] * 14), positional(READY * 2),
               JointState(name=['x'], position=[]), JointState(name=NAMES, position=[0.0] * 3),
               JointState(name=['/'] * 14, position=READY), positional([1e308] * 14)]
        for state in bad:
            for all_contacts in (False, True):
                res = self.call(state, all_contacts)
                self.assertNotEqual(res.error_code.val, ErrorCodes.SUCCESS, res.message)
        self.assertTrue(rosnode.rosnode_ping('/armada_planner', max_count=1))
        res = self.call(positional(READY))
        self.assert_code(res, ErrorCodes.SUCCESS)
        self.assertTrue(res.valid)


if __name__ == '__main__':
    rospy.init_node('check_state_test', anonymous=True)
    rostest.rosrun(PKG, 'check_state', CheckStateTest)
