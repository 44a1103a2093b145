#!/usr/bin/env python3
"""bench/torch_td3_env.py on our envs through the C interface: a short Pendulum run trains and
evaluates (ten 200-step episodes, a return within the env's bounds), and an unknown env or bad
arguments end with exit status 2 and a message naming them. Needs python3-torch and the
workspace's libtla_core.so (the test's environment is catkin's)."""
import os
import re
import subprocess
import sys
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'bench', 'torch_td3_env.py')


def run(*args):
    env = dict(os.environ, OMP_NUM_THREADS='1', OPENBLAS_NUM_THREADS='1')
    return subprocess.run([sys.executable, SCRIPT] + list(args), capture_output=True, text=True, timeout=300, env=env)


class TorchTd3Env(unittest.TestCase):
    def test_a_short_run_trains_and_evaluates(self):
        args = ['--env', 'Pendulum-v1', '--seeds', '0,1', '--steps', '300', '--start-steps', '100']
        result = run(*args, '--eval-every', '100')
        self.assertEqual(result.returncode, 0, result.stderr)
        row = r'return (-?[\d.]+) length ([\d.]+) jerk ([\d.]+) distinct_actions (\d+) saturated ([\d.]+)'
        rows = re.findall(r'^seed (\d+) ' + row, result.stdout, re.M)
        self.assertEqual([r[0] for r in rows], ['0', '1'], result.stdout)
        # The evaluations along the way: after 100 steps (no update yet) and 200 (99 updates); 300
        # is the final one. They differ: the actor learned between them.
        curve = re.findall(r'^seed (\d+) step (\d+) ' + row, result.stdout, re.M)
        self.assertEqual([(r[0], r[1]) for r in curve], [('0', '100'), ('0', '200'), ('1', '100'), ('1', '200')])
        self.assertNotEqual(curve[0][2], curve[1][2])
        # Evaluating along the way takes nothing from the training's random streams.
        plain = run(*args)
        self.assertEqual(plain.returncode, 0, plain.stderr)
        self.assertEqual(re.findall(r'^seed \d+ return .*$', plain.stdout, re.M),
                         re.findall(r'^seed \d+ return .*$', result.stdout, re.M))
        for ret, length, jerk, distinct, saturated in [r[1:] for r in rows] + [r[2:] for r in curve]:
            # Pendulum: 200 steps, each costing between 0 and about 16.3; actions in [-2, 2]
            self.assertEqual(float(length), 200.0)
            self.assertTrue(-200 * 16.3 <= float(ret) <= 0.0, ret)
            self.assertTrue(0.0 <= float(jerk) <= 4.0, jerk)
            self.assertGreater(int(distinct), 1)
            self.assertTrue(0.0 <= float(saturated) <= 1.0)
        self.assertIn('short 0 of 2 seeds', result.stdout)

    def test_an_unknown_env_is_refused_with_the_known_names(self):
        result = run('--env', 'Nope-v0', '--seeds', '0', '--steps', '300', '--start-steps', '200')
        self.assertEqual(result.returncode, 2)
        self.assertIn("unknown environment 'Nope-v0'", result.stderr)
        self.assertIn('Pendulum-v1', result.stderr)

    def test_bad_arguments_are_refused_by_name(self):
        result = run('--seeds', '1-x')
        self.assertEqual(result.returncode, 2)
        self.assertIn('--seeds', result.stderr)
        result = run('--eval-every', '-5')
        self.assertEqual(result.returncode, 2)
        self.assertIn('--eval-every: expected a step count >= 0', result.stderr)
        result = run('--steps', '100', '--start-steps', '200')
        self.assertEqual(result.returncode, 2)
        self.assertIn('--steps: expected more than --start-steps (200)', result.stderr)


if __name__ == '__main__':
    unittest.main()
