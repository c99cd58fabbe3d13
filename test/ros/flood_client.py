#!/usr/bin/python3
"""Helper of robustness_test.py: sends N plan goals back to back from a process of its own, whose
goal publisher keeps 1000 messages (rospy's action client keeps 10 and would drop them here, at
the client), and prints how many the server acknowledged and how many it refused as
"acknowledged=A refused=R of N". Arguments: the planner node, N."""
import sys
import time

import actionlib
import rospy
from actionlib.action_client import CommState

from armada.msg import PlanAction
from armada_test_support import SINGLE_GOAL, SINGLE_START, plan_goal


def wait(cond, timeout=30.0):
    """Polls cond() for up to timeout seconds (a guard against a hang)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and not cond():
        time.sleep(0.01)


def main():
    node, count = sys.argv[1], int(sys.argv[2])
    rospy.init_node('flood_client', anonymous=True)
    rospy.set_param('~actionlib_client_pub_queue_size', 1000)
    rospy.set_param('actionlib_client_pub_queue_size', 1000)
    client = actionlib.ActionClient(node + '/plan', PlanAction)
    if not client.wait_for_server(rospy.Duration(10.0)):
        print('no server')
        return 1
    goal = plan_goal(SINGLE_START, SINGLE_GOAL, time_budget=60.0)
    handles = [client.send_goal(goal) for _ in range(count)]
    wait(lambda: not any(h.get_comm_state() == CommState.WAITING_FOR_GOAL_ACK for h in handles))
    # One more goal (cancelled once acknowledged, unless refused): the node takes goals in order
    # and answers a refusal at once, so this goal's answer comes after every answer to the
    # others on the one result topic, and every refusal has arrived once it has.
    last = client.send_goal(goal)
    wait(lambda: last.get_comm_state() != CommState.WAITING_FOR_GOAL_ACK)
    if last.get_result() is None:
        last.cancel()
    wait(lambda: last.get_result() is not None)
    acked = sum(h.get_comm_state() != CommState.WAITING_FOR_GOAL_ACK for h in handles)
    refused = sum(h.get_comm_state() == CommState.DONE and h.get_result() is not None and
                  'queue' in h.get_result().message for h in handles)
    print('acknowledged=%d refused=%d of %d' % (acked, refused, count), flush=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
