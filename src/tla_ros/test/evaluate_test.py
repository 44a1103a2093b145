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


def evaluate_launch(*args):
    return subprocess.run(['roslaunch', 'tla_ros', 'evaluate.launch', 'run:=' + RUN, 'episodes:=3', 'ns:=evaluate']
                          + list(args), capture_output=True, text=True, timeout=200)


class Evaluate(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(RUN, ignore_errors=True)
        train = subprocess.run(['rosrun', 'tla_core', 'tla_train', '--seed', '5', '--steps', '600',
                                '--set', 'start_steps=200', 'eval_frequency=300', 'eval_episodes=3',
                                'hidden=[32,32]', 'batch_size=32', 'replay_capacity=5000', '--run-dir', RUN],
                               capture_output=True, text=True, timeout=200)
        assert train.returncode == 0, train.stdout + train.stderr

    def test_reproduces_the_final_evaluation(self):
        progress_before = open(os.path.join(RUN, 'progress.csv')).read()

        out = evaluate_launch('record:=true')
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

    def test_a_gate_held_open_or_closed_writes_its_own_table_as_tla_train_does(self):
        # Pendulum-v1: 200-step episodes, slow period 6, so 34 windows an episode
        learned = os.path.join(RUN, 'evaluation.txt')
        learned_before = open(learned).read() if os.path.exists(learned) else None
        for gate, decisions, fast_steps in (('open', '200.00', '200.00'), ('closed', '34.00', '0.00')):
            out = evaluate_launch('eval_gate:=' + gate)
            table = os.path.join(RUN, 'evaluation_gate_%s.txt' % gate)
            self.assertTrue(os.path.exists(table), out.stdout + out.stderr)
            through_graph = table_numbers(table)
            self.assertEqual(through_graph[2:4], [decisions, fast_steps], gate)
            self.assertIn('gate ' + gate, open(table).read())
            one_process = subprocess.run(['rosrun', 'tla_core', 'tla_train', '--eval-only', RUN, '--episodes', '3',
                                          '--set', 'eval_gate=' + gate], capture_output=True, text=True, timeout=200)
            self.assertEqual(one_process.returncode, 0, one_process.stdout + one_process.stderr)
            self.assertEqual(table_numbers(table), through_graph, gate)
        self.assertEqual(open(learned).read() if os.path.exists(learned) else None, learned_before)


if __name__ == '__main__':
    rospy.init_node('evaluate_test')
    rostest.rosrun('tla_ros', 'evaluate', Evaluate)
