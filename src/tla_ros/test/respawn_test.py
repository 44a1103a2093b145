#!/usr/bin/env python3
"""Kills the learner process of a running graph (one process per node) with SIGKILL after its
second checkpoint. roslaunch restarts it; it goes on from its newest checkpoint in the next
generation, and the run finishes: progress.csv holds one row per evaluation, unique by step, and
the run's files are complete. Byte identity with the uninterrupted run is not asked of a respawn;
the test reports whether it holds."""
import filecmp
import os
import signal
import subprocess
import time
import unittest

import rospy
import rostest
from tla_msgs.msg import LearnerStatus


class Respawn(unittest.TestCase):
    def setUp(self):
        self.generations = set()
        rospy.Subscriber('/tla/learner/status', LearnerStatus, lambda m: self.generations.add(m.generation),
                         queue_size=100)

    def test_a_killed_learner_comes_back_and_the_run_finishes(self):
        root = rospy.get_param('~run_dir')
        graph = os.path.join(root, 'graph')
        steps = rospy.get_param('~steps')
        every = rospy.get_param('~eval_frequency')
        deadline = time.time() + 300
        while not os.path.exists(os.path.join(graph, 'resume', 'step_1000', 'MANIFEST')) and time.time() < deadline:
            time.sleep(0.02)
        learner = subprocess.run(['pgrep', '-f', 'tla_ros/learner __name:=learner'], capture_output=True, text=True)
        pids = [int(p) for p in learner.stdout.split()]
        self.assertEqual(len(pids), 1, learner.stdout)
        os.kill(pids[0], signal.SIGKILL)

        final = os.path.join(graph, 'final_evaluation.txt')
        while not os.path.exists(final) and time.time() < deadline:
            time.sleep(0.2)
        self.assertTrue(os.path.exists(final), 'the run did not finish after the learner was killed')
        self.assertIn(1, self.generations, 'the restarted learner did not report generation 1')
        with open(os.path.join(graph, 'progress.csv')) as f:
            rows = f.read().strip().split('\n')[1:]
        evaluated = [int(row.split(',')[0]) for row in rows]
        self.assertEqual(evaluated, list(range(0, steps + 1, every)))
        for name in ['weights/slow.bin', 'weights/fast.bin', 'weights/gate.bin', 'episodes.csv']:
            self.assertTrue(os.path.exists(os.path.join(graph, name)), name)

        trainer = os.path.join(root, 'trainer')
        out = subprocess.run(['rosrun', 'tla_core', 'tla_train', '--config', os.path.join(graph, 'config.yaml'),
                              '--run-dir', trainer], capture_output=True, text=True, timeout=300)
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        same = all(filecmp.cmp(os.path.join(graph, n), os.path.join(trainer, n), shallow=False)
                   for n in ['weights/slow.bin', 'weights/fast.bin', 'weights/gate.bin', 'episodes.csv', 'progress.csv'])
        print('respawn: the run after the restart is %s the uninterrupted run' %
              ('byte for byte' if same else 'not byte for byte'))


if __name__ == '__main__':
    rospy.init_node('respawn_test')
    rostest.rosrun('tla_ros', 'respawn', Respawn)
