#!/usr/bin/env python3
"""Trains a tiny run in process, then evaluates its weights through the graph with
evaluate.launch: the same weights on the same evaluation env seeds must give exactly the run's
final evaluation, and the run's own files must be left as they were."""
import os
import shutil
import subprocess
import unittest

import rosbag
import rospy
import rostest

RUN = '/tmp/tla_rostest/evaluate_run'


def table_numbers(path):
    """The numeric columns of the one result row of an evaluation table (the label is dropped)."""
    with open(path) as f:
        row = f.read().strip().split('\n')[1]
    return row.split()[-9:]


class Evaluate(unittest.TestCase):
    def test_reproduces_the_final_evaluation(self):
        shutil.rmtree(RUN, ignore_errors=True)
        train = subprocess.run(['rosrun', 'tla_core', 'tla_train', '--seed', '5', '--steps', '600',
                                '--set', 'start_steps=200', 'eval_frequency=300', 'eval_episodes=3',
                                'hidden=[32,32]', 'batch_size=32', 'replay_capacity=5000', '--run-dir', RUN],
                               capture_output=True, text=True, timeout=200)
        self.assertEqual(train.returncode, 0, train.stdout + train.stderr)
        progress_before = open(os.path.join(RUN, 'progress.csv')).read()

        out = subprocess.run(['roslaunch', 'tla_ros', 'evaluate.launch', 'run:=' + RUN, 'episodes:=3',
                              'ns:=evaluate', 'record:=true'], capture_output=True, text=True, timeout=200)
        evaluation = os.path.join(RUN, 'evaluation.txt')
        self.assertTrue(os.path.exists(evaluation), out.stdout + out.stderr)
        self.assertIn('evaluating the weights in', out.stdout + out.stderr)
        self.assertEqual(table_numbers(evaluation), table_numbers(os.path.join(RUN, 'final_evaluation.txt')))

        self.assertEqual(open(os.path.join(RUN, 'progress.csv')).read(), progress_before)
        bag = rosbag.Bag(os.path.join(RUN, 'evaluation.bag'))
        stats = [m for _, m, _ in bag.read_messages(topics=['/evaluate/episode'])]
        bag.close()
        self.assertEqual(len(stats), 3)
        self.assertTrue(all(m.evaluation for m in stats))


if __name__ == '__main__':
    rospy.init_node('evaluate_test')
    rostest.rosrun('tla_ros', 'evaluate', Evaluate)
