#!/usr/bin/env python3
"""Runs tla_train with the graph's resolved config and seed, and checks that the graph produced
the same episodes (returns, decisions, every metric, bit for bit) and the same final weights."""
import filecmp
import os
import subprocess
import time
import unittest

import rospy
import rostest


class GraphEqualsTrainer(unittest.TestCase):
    def test_same_run(self):
        root = rospy.get_param('~run_dir')
        graph = os.path.join(root, 'graph')
        trainer = os.path.join(root, 'trainer')
        deadline = time.time() + 360
        while not os.path.exists(os.path.join(graph, 'final_evaluation.txt')) and time.time() < deadline:
            time.sleep(0.5)
        self.assertTrue(os.path.exists(os.path.join(graph, 'final_evaluation.txt')), 'the graph run did not finish')

        out = subprocess.run(['rosrun', 'tla_core', 'tla_train', '--config', os.path.join(graph, 'config.yaml'),
                              '--run-dir', trainer], capture_output=True, text=True, timeout=300)
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)

        with open(os.path.join(graph, 'episodes.csv')) as f:
            graph_rows = f.read().strip().split('\n')
        with open(os.path.join(trainer, 'episodes.csv')) as f:
            trainer_rows = f.read().strip().split('\n')
        self.assertGreater(len(trainer_rows), 10)
        self.assertEqual(graph_rows, trainer_rows)
        for agent in ['slow', 'fast', 'gate']:
            a = os.path.join(graph, 'weights', agent + '.bin')
            b = os.path.join(trainer, 'weights', agent + '.bin')
            self.assertTrue(filecmp.cmp(a, b, shallow=False), agent + ' weights differ')


if __name__ == '__main__':
    rospy.init_node('graph_equals_trainer_test')
    rostest.rosrun('tla_ros', 'graph_equals_trainer', GraphEqualsTrainer)
