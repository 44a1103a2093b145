#!/usr/bin/env python3
"""The sim's side of liveness, with the test as the switch (/sim_live/publishers/switch): when the
action for its observation has not come within stall_timeout (1 s here), the sim logs a WARN
naming what it waits for and from whom, and publishes the same observation again; the answer then
steps it once, and the same answer again (a repeat from the owner) changes nothing. NodeStatus
counts the stall, the resend and the repeat."""
import subprocess
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Log
from std_msgs.msg import String
from tla_msgs.msg import Action, EpisodeStats, NodeStatus, Observation

NS = '/sim_live'


class SimLiveness(unittest.TestCase):
    def wait_for(self, condition, timeout=20.0):
        deadline = time.time() + timeout
        while not condition() and time.time() < deadline:
            time.sleep(0.02)
        return condition()

    def test_a_lost_action_is_asked_for_again(self):
        observations, logs, status = [], [], {}
        rospy.set_param(NS + '/env', 'Pendulum-v1')
        rospy.set_param(NS + '/config_overrides', 'steps=50 eval_episodes=1 eval_frequency=0')
        rospy.set_param(NS + '/ready_nodes', 'sim_liveness_test')
        rospy.set_param(NS + '/stall_timeout', 1.0)
        rospy.set_param(NS + '/publishers/switch', rospy.get_name())
        actions = rospy.Publisher(NS + '/action', Action, queue_size=10)
        subscribers = [rospy.Subscriber(NS + '/episode', EpisodeStats, lambda m: None),
                       rospy.Subscriber(NS + '/observation', Observation, observations.append),
                       rospy.Subscriber('/rosout', Log, logs.append, queue_size=1000),
                       rospy.Subscriber(NS + '/node_status', NodeStatus, lambda m: status.__setitem__(m.node, m))]
        ready = rospy.Publisher(NS + '/ready', String, queue_size=1, latch=True)
        ready.publish(String(data='sim_liveness_test'))
        sim = subprocess.Popen(['rosrun', 'tla_ros', 'sim', '__ns:=' + NS, '__name:=sim'],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        try:
            self.assertTrue(self.wait_for(lambda: observations), 'no observation')
            # The start's evaluation episode: its first observation, then nothing from us.
            first = observations[0]
            self.assertTrue(self.wait_for(lambda: len(observations) >= 2, timeout=5.0), 'no observation sent again')
            again = observations[1]
            self.assertEqual((again.episode, again.step, list(again.state)), (first.episode, first.step, list(first.state)))
            self.assertTrue(self.wait_for(lambda: any(
                m.level == Log.WARN and 'sim: waited' in m.msg and 'the action of episode %d step 0' % first.episode in m.msg
                and rospy.get_name() in m.msg for m in logs)), [m.msg for m in logs])
            answer = Action(episode=first.episode, step=first.step, action=[0.5])
            actions.publish(answer)
            self.assertTrue(self.wait_for(lambda: any(o.step == 1 for o in observations)), 'the step did not happen')
            count = len([o for o in observations if o.step == 1])
            actions.publish(answer)  # the same answer again: no second step
            time.sleep(0.5)
            self.assertEqual(len([o for o in observations if o.step == 2]), 0)
            self.assertEqual(len([o for o in observations if o.step == 1]), count)
            self.assertTrue(self.wait_for(lambda: 'sim' in status and status['sim'].stalls >= 1 and
                                          status['sim'].resent >= 1 and status['sim'].duplicates >= 1),
                            str(status.get('sim')))
        finally:
            sim.terminate()
            sim.wait(timeout=10)
            for s in subscribers:
                s.unregister()


if __name__ == '__main__':
    rospy.init_node('sim_liveness_test')
    rostest.rosrun('tla_ros', 'sim_liveness', SimLiveness)
