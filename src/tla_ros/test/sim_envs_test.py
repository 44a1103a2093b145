#!/usr/bin/env python3
"""Starts the sim node alone for each env and plays the rest of the graph: the first observation
has the env's size, an action of the env's size steps it, and a wrong size is refused."""
import subprocess
import time
import unittest

import rospy
from std_msgs.msg import String
import rostest
from tla_msgs.msg import Action, EpisodeStats, Observation

ENVS = {  # name: (observation size, action size)
    'Pendulum-v1': (3, 1),
    'MountainCarContinuous-v0': (2, 1),
    'LunarLanderContinuous-v2': (8, 2),
    'InvertedPendulum-v2': (4, 1),
    'InvertedDoublePendulum-v2': (11, 1),
    'Hopper-v2': (11, 3),
    'Walker2d-v2': (17, 6),
    'HalfCheetah-v2': (17, 6),
    'Ant-v2': (111, 8),
    'Gridworld-Straight': (2, 1),
    'Gridworld-Slalom': (2, 1),
    'Gridworld-Combined': (2, 1),
}


class SimEnvs(unittest.TestCase):
    def serve(self, env, ns):
        observations = []
        rospy.set_param('/%s/env' % ns, env)
        overrides = 'steps=5 eval_episodes=1 eval_frequency=0'
        if env.startswith('Gridworld'):
            overrides += ' algo=tla_tabular'  # the gridworlds take the tabular agents
        rospy.set_param('/%s/config_overrides' % ns, overrides)
        rospy.set_param('/%s/ready_nodes' % ns, 'sim_envs_test')
        # This test acts as the switch: the sim takes actions only from the switch's caller id.
        rospy.set_param('/%s/publishers/switch' % ns, rospy.get_name())
        action_pub = rospy.Publisher('/%s/action' % ns, Action, queue_size=10)
        episode_sub = rospy.Subscriber('/%s/episode' % ns, EpisodeStats, lambda m: None)
        obs_sub = rospy.Subscriber('/%s/observation' % ns, Observation, observations.append)
        ready = rospy.Publisher('/%s/ready' % ns, String, queue_size=1, latch=True)
        ready.publish(String(data='sim_envs_test'))
        sim = subprocess.Popen(['rosrun', 'tla_ros', 'sim', '__ns:=/' + ns, '__name:=sim'],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        try:
            deadline = time.time() + 30
            while not observations and time.time() < deadline:
                time.sleep(0.05)
            self.assertTrue(observations, env + ': no observation')
            first = observations[0]
            obs_size, action_size = ENVS[env]
            self.assertEqual(len(first.state), obs_size, env)
            # A wrong size is refused: nothing new arrives.
            action_pub.publish(Action(episode=first.episode, step=first.step, action=[0.0] * (action_size + 1)))
            time.sleep(0.3)
            self.assertEqual(len(observations), 1, env)
            action_pub.publish(Action(episode=first.episode, step=first.step, action=[0.0] * action_size))
            deadline = time.time() + 10
            while len(observations) < 2 and time.time() < deadline:
                time.sleep(0.05)
            self.assertGreaterEqual(len(observations), 2, env + ': the step did not happen')
            self.assertEqual(observations[1].step, 1)
            self.assertEqual(len(observations[1].state), obs_size)
        finally:
            sim.terminate()
            sim.wait(timeout=10)
            for handle in (action_pub, episode_sub, obs_sub):
                handle.unregister()

    def test_every_env(self):
        for i, env in enumerate(ENVS):
            self.serve(env, 'sim_env_%d' % i)


if __name__ == '__main__':
    rospy.init_node('sim_envs_test')
    rostest.rosrun('tla_ros', 'sim_envs', SimEnvs)
