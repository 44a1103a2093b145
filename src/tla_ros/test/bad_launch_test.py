#!/usr/bin/env python3
"""Each node refuses a bad configuration with a FATAL message naming the parameter and exits;
train.launch with an unknown env ends instead of hanging."""
import subprocess
import unittest

import rospy
import rostest

NODES = ['sim', 'slow_policy', 'fast_policy', 'switch', 'learner']


class BadLaunch(unittest.TestCase):
    def run_node(self, node, ns, overrides):
        rospy.set_param('/%s/config_overrides' % ns, overrides)
        rospy.set_param('/%s/run_dir' % ns, '/tmp/tla_rostest/bad_launch_' + ns)
        out = subprocess.run(['rosrun', 'tla_ros', node, '__ns:=/' + ns, '__name:=' + node],
                             capture_output=True, text=True, timeout=60)
        return out.returncode, out.stdout + out.stderr

    def check_all_nodes(self, ns, overrides, message):
        for node in NODES:
            code, output = self.run_node(node, ns, overrides)
            self.assertEqual(code, 1, node + ': ' + output)
            self.assertIn(message, output, node)

    def test_unknown_env(self):
        self.check_all_nodes('bad_env', 'env=Nope-v0', "env: unknown environment 'Nope-v0'; known: ")

    def test_slow_period_below_one(self):
        self.check_all_nodes('bad_tau', 'slow_period=0', 'slow_period: expected an integer >= 1, got 0')

    def test_negative_batch_size(self):
        self.check_all_nodes('bad_batch', 'batch_size=-3', 'batch_size: expected an integer >= 1, got -3')

    def test_launch_with_unknown_env_ends(self):
        out = subprocess.run(['roslaunch', 'tla_ros', 'train.launch', 'env:=Nope-v0', 'ns:=bad_launch',
                              'run_dir:=/tmp/tla_rostest/bad_launch_roslaunch'],
                             capture_output=True, text=True, timeout=120)
        self.assertIn("unknown environment 'Nope-v0'", out.stdout + out.stderr)


if __name__ == '__main__':
    rospy.init_node('bad_launch_test')
    rostest.rosrun('tla_ros', 'bad_launch', BadLaunch)
