#!/usr/bin/env python3
"""scripts/actor_output on network files written here in the TLAW1 layout (tla_core/nn/network_file.h):
the pre-activation and action it prints are the network's, a pre-activation past Eigen's tanh clamp is
marked saturated, --checkpoints goes through a run's checkpoints in step order, and bad input ends
with exit status 2 and a message naming it. No ROS master needed."""
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts', 'actor_output')


def write_network(path, bias_out, scale=2.0):
    """A 2 -> 2 -> 1 network: hidden = relu([x0 - x1, x1]), z = 1.0 * h0 + 0.5 * h1 + bias_out.
    Weights are stored column-major (out x in), then the biases, layer by layer."""
    w1 = [[1.0, -1.0], [0.0, 1.0]]  # rows = outputs
    b1 = [0.0, 0.0]
    w2 = [[1.0, 0.5]]
    params = []
    for weights, bias in ((w1, b1), (w2, [bias_out])):
        rows, cols = len(weights), len(weights[0])
        params += [weights[r][c] for c in range(cols) for r in range(rows)]
        params += bias
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'wb') as f:
        f.write(b'TLAW1 2 2 1 | tanh %g\n' % scale)
        f.write(struct.pack('<%df' % len(params), *params))


def actor_output(*args):
    return subprocess.run([sys.executable, SCRIPT] + list(args), capture_output=True, text=True, timeout=60)


def rows(stdout):
    return re.findall(r'^(final|step \d+|\S+\.bin)\s+(\d+)\s+\[(\S+)\]\s+\[(\S+)\]\s*(saturated)?', stdout, re.M)


class ActorOutput(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.dir)

    def test_prints_the_networks_pre_activation_and_action(self):
        run = os.path.join(self.dir, 'run')
        write_network(os.path.join(run, 'weights', 'fast.bin'), bias_out=0.25)
        result = actor_output(run, '--obs', '3,1', '--obs', '0,2')
        self.assertEqual(result.returncode, 0, result.stderr)
        found = rows(result.stdout)
        # obs (3, 1): h = (2, 1), z = 2 + 0.5 + 0.25 = 2.75; obs (0, 2): h = (0, 2), z = 1.25
        self.assertEqual([(r[1], float(r[2])) for r in found], [('0', 2.75), ('1', 1.25)])
        self.assertAlmostEqual(float(found[0][3]), 2.0 * 0.99183, places=3)  # 2 * tanh(2.75)
        self.assertEqual([r[4] for r in found], ['', ''])

    def test_marks_a_pre_activation_past_the_tanh_clamp(self):
        path = os.path.join(self.dir, 'net.bin')
        write_network(path, bias_out=8.5)
        result = actor_output(path, '--obs', '0,0', '--obs', '-20,0')
        self.assertEqual(result.returncode, 0, result.stderr)
        found = rows(result.stdout)
        self.assertEqual([float(r[2]) for r in found], [8.5, 8.5])
        self.assertEqual([r[4] for r in found], ['saturated', 'saturated'])
        write_network(path, bias_out=7.5)
        self.assertEqual([r[4] for r in rows(actor_output(path, '--obs', '0,0').stdout)], [''])

    def test_goes_through_the_checkpoints_in_step_order(self):
        run = os.path.join(self.dir, 'run')
        for step, bias in ((1000, 1.0), (200, 0.5), (30000, 9.0)):
            write_network(os.path.join(run, 'checkpoints', 'step_%d' % step, 'fast.bin'), bias_out=bias)
        os.makedirs(os.path.join(run, 'checkpoints', 'step_5'))  # no fast.bin: not listed
        result = actor_output(run, '--checkpoints')
        self.assertEqual(result.returncode, 0, result.stderr)
        found = rows(result.stdout)
        self.assertEqual([(r[0], float(r[2]), r[4]) for r in found],
                         [('step 200', 0.5, ''), ('step 1000', 1.0, ''), ('step 30000', 9.0, 'saturated')])

    def test_bad_input_is_refused_by_name(self):
        path = os.path.join(self.dir, 'net.bin')
        write_network(path, bias_out=0.0)
        result = actor_output(path, '--obs', '1,2,3')
        self.assertEqual(result.returncode, 2)
        self.assertIn("--obs: expected 2 values (the network's input size), got 3", result.stderr)
        result = actor_output(path, '--obs', '1,x')
        self.assertEqual(result.returncode, 2)
        self.assertIn('--obs: expected comma-separated numbers', result.stderr)
        with open(path, 'wb') as f:
            f.write(b'not a network\n')
        result = actor_output(path)
        self.assertEqual(result.returncode, 2)
        self.assertIn('not a TLAW1 network file', result.stderr)
        write_network(path, bias_out=0.0)
        with open(path, 'ab') as f:
            f.write(b'\0\0\0\0')
        result = actor_output(path)
        self.assertEqual(result.returncode, 2)
        self.assertIn('expected 9 parameters', result.stderr)
        result = actor_output(path, '--checkpoints')
        self.assertEqual(result.returncode, 2)
        self.assertIn('--checkpoints needs a run directory', result.stderr)
        result = actor_output(os.path.join(self.dir, 'missing'))
        self.assertEqual(result.returncode, 2)
        self.assertIn('No such file', result.stderr)


if __name__ == '__main__':
    unittest.main()
