#!/usr/bin/env python3
"""Sends malformed, non-finite and stale actions to the sim and malformed transitions to the
learner of a running graph, as one of the switch's publishers (bad_input.test lets it in): each
malformed one is rejected with an error naming the field, a repeat of a transition learned
already is ignored, and the graph keeps running and learning."""
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Log
from tla_msgs.msg import Action, LearnerStatus, NodeStatus, Observation, Transition


class BadInput(unittest.TestCase):
    def setUp(self):
        self.logs = []
        self.observation = None
        self.status = None
        rospy.Subscriber('/rosout', Log, lambda m: self.logs.append(m), queue_size=1000)
        rospy.Subscriber('/tla/observation', Observation, self.on_observation, queue_size=1000)
        rospy.Subscriber('/tla/learner/status', LearnerStatus, lambda m: setattr(self, 'status', m), queue_size=10)
        self.node_status = {}
        rospy.Subscriber('/tla/node_status', NodeStatus, lambda m: self.node_status.__setitem__(m.node, m),
                         queue_size=100)
        self.actions = rospy.Publisher('/tla/action', Action, queue_size=10)
        self.transitions = rospy.Publisher('/tla/transition', Transition, queue_size=10)

    def on_observation(self, msg):
        self.observation = msg

    def wait_for(self, condition, timeout=60.0):
        deadline = time.time() + timeout
        while not condition() and time.time() < deadline and not rospy.is_shutdown():
            time.sleep(0.05)
        return condition()

    def error_from(self, node, text):
        # In a nodelet manager every node logs under the manager's name; the message names the node.
        short = node.split('/')[-1] + ':'
        return any(m.level >= Log.ERROR and (m.name == node or m.msg.startswith(short)) and text in m.msg
                   for m in self.logs)

    def test_rejects_and_keeps_running(self):
        self.assertTrue(self.wait_for(lambda: self.status is not None and self.status.updates > 20))
        self.assertTrue(self.wait_for(lambda: self.actions.get_num_connections() > 0 and
                                      self.transitions.get_num_connections() > 0))
        obs = self.observation
        self.actions.publish(Action(episode=obs.episode, step=obs.step, action=[0.1, 0.2]))
        self.actions.publish(Action(episode=obs.episode, step=obs.step, action=[float('nan')]))
        self.actions.publish(Action(episode=obs.episode + 1000, step=3, action=[0.5]))
        self.transitions.publish(Transition(episode=obs.episode, step=obs.step, total_step=10**9,
                                            state=[0.0] * 4, slow_action=[0.0], action=[0.0], next_state=[0.0] * 3))
        self.transitions.publish(Transition(episode=obs.episode, step=obs.step, total_step=10**9, state=[0.0] * 3,
                                            slow_action=[0.0], action=[0.0], next_state=[0.0] * 3,
                                            reward=float('nan')))
        self.transitions.publish(Transition(episode=0, step=0, total_step=0, state=[0.0] * 3, slow_action=[0.0],
                                            action=[0.0], next_state=[0.0] * 3))

        self.assertTrue(self.wait_for(lambda: self.error_from('/tla/sim', 'action: expected 1 values, got 2')),
                        [m.msg for m in self.logs])
        self.assertTrue(self.wait_for(lambda: self.error_from('/tla/sim', 'action[0]: expected a finite number')))
        self.assertTrue(self.wait_for(lambda: self.error_from('/tla/sim', 'stale or out of order')))
        self.assertTrue(self.wait_for(lambda: self.error_from('/tla/learner', 'state: expected 3 values, got 4')))
        self.assertTrue(self.wait_for(lambda: self.error_from('/tla/learner', 'reward: expected a finite number')))
        # The step-0 transition repeats one learned long ago: ignored, counted, no error.
        self.assertTrue(self.wait_for(lambda: 'learner' in self.node_status and
                                      self.node_status['learner'].duplicates >= 1))
        self.assertFalse(self.error_from('/tla/learner', 'stale or duplicate'))

        # Still running and learning; nothing learned was reset.
        updates = self.status.updates
        steps = self.observation.total_steps
        self.assertTrue(self.wait_for(lambda: self.status.updates > updates + 20))
        self.assertGreater(self.observation.total_steps, steps + 20)
        self.assertEqual(self.status.rejected, 2)
        self.assertGreaterEqual(self.status.slow_version, updates)


if __name__ == '__main__':
    rospy.init_node('bad_input_test')
    rostest.rosrun('tla_ros', 'bad_input', BadInput)
