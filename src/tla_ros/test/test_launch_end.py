#!/usr/bin/env python3
"""A run's launch ends cleanly: train.launch exits 0 once the run is complete, in one manager
(nodelet:=true) and with one process per node, and after the final evaluation table comes
nothing but roslaunch's own lines as it stops the processes: no warning, no error, no
'REQUIRED process has died' banner, no nodelet loader waiting for its manager."""
import os
import re
import shutil
import subprocess
import tempfile
import unittest

from launch_process import free_port, plain

# roslaunch's own lines as it stops a launch (its parallel killers may print two on one line).
ROSLAUNCH_STOPPING = re.compile(r'^((\[[^\]]+\] killing on exit)+|shutting down processing monitor\.\.\.|'
                                r'\.\.\. shutting down processing monitor complete|done)$')


class LaunchEnd(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='tla_launch_end_')

    def tearDown(self):
        shutil.rmtree(self.root, ignore_errors=True)

    def run_launch(self, *args):
        env = dict(os.environ, ROS_LOG_DIR=os.path.join(self.root, 'log'))
        run_dir = os.path.join(self.root, 'run')
        done = subprocess.run(
            ['roslaunch', '-p', str(free_port()), 'tla_ros', 'train.launch', 'steps:=600', 'run_dir:=' + run_dir,
             'overrides:=start_steps=200 eval_frequency=300 eval_episodes=2 hidden=[16,16] batch_size=16'] + list(args),
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env, timeout=240)
        lines = [line.strip() for line in plain(done.stdout).splitlines()]
        return done.returncode, [line for line in lines if line], run_dir

    def check_clean_end(self, *args):
        code, lines, run_dir = self.run_launch(*args)
        text = '\n'.join(lines)
        self.assertEqual(code, 0, text[-3000:])
        self.assertTrue(os.path.exists(os.path.join(run_dir, 'final_evaluation.txt')), text[-3000:])
        table = [i for i, line in enumerate(lines) if 'final evaluation (2 episodes)' in line]
        self.assertEqual(len(table), 1, text[-3000:])
        after = lines[table[0] + 1:]
        # The table: its header and its row.
        self.assertTrue(after[0].startswith('run '), text[-3000:])
        self.assertTrue(after[1].startswith('Pendulum-v1 seed 0'), text[-3000:])
        for line in after[2:]:
            self.assertRegex(line, ROSLAUNCH_STOPPING, 'after the final table:\n' + '\n'.join(after))
        for word in ['WARN', 'ERROR', 'REQUIRED process', 'waitForService', 'Unloading nodelet']:
            self.assertNotIn(word, text)

    def test_the_nodelet_graph_ends_with_its_final_table(self):
        self.check_clean_end()

    def test_the_graph_of_processes_ends_with_its_final_table(self):
        self.check_clean_end('nodelet:=false', 'record:=true')


if __name__ == '__main__':
    unittest.main()
