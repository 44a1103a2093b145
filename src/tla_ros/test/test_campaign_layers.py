#!/usr/bin/env python3
"""campaign layers (scripts/tla_campaign/layers.py) with a stand-in tla_train that writes the
table it is asked for: a finished TLA run gets both layers evaluated once (again only with
--again) and the tables copied to its results; a run of another algorithm, an unfinished run and
a failing tla_train, a config that is not a mapping and a run a campaign holds are named and
counted, and the others go on; a timeout that is not positive is refused. No ROS master needed."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts', 'campaign')
sys.path.insert(0, os.path.dirname(SCRIPT))
from tla_campaign import run_dir as rd  # noqa: E402
HEADER = 'run  episodes  return  (std)  decisions  fast_steps  repeat_%  jerk  MMACs  length  AUC\n'
# Writes <run dir>/evaluation_gate_<gate>.txt for `--eval-only <run dir> --set eval_gate=<gate>`,
# logs each call, and fails for a run directory named "broken".
STAND_IN = '''#!/bin/sh
echo "$@" >> "%s"
case "$2" in *broken*) echo "tla_train: no weights in $2" >&2; exit 3;; esac
gate=${4#eval_gate=}
printf '%s' > "$2/evaluation_gate_$gate.txt"
printf 'Env tla seed 0, gate %%s  10  %%s 1.0 5.0 5.0 0.0 0.0 1.0 100.0 nan\\n' "$gate" \
  "$([ "$gate" = open ] && echo 7807.60 || echo 6423.41)" >> "$2/evaluation_gate_$gate.txt"
'''


class Layers(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='tla_layers_test_')
        self.calls = os.path.join(self.root, 'calls')
        self.tla_train = os.path.join(self.root, 'tla_train')
        with open(self.tla_train, 'w') as f:
            f.write(STAND_IN % (self.calls, HEADER.replace('%', '%%')))
        os.chmod(self.tla_train, 0o755)
        self.results = os.path.join(self.root, 'results')

    def tearDown(self):
        shutil.rmtree(self.root, ignore_errors=True)

    def run_dir(self, env, algo, finished=True, published=True):
        path = os.path.join(self.root, 'runs', env, algo, 'seed0')
        os.makedirs(path)
        with open(os.path.join(path, 'config.yaml'), 'w') as f:
            f.write('algo: %s\n' % algo)
        if finished:
            with open(os.path.join(path, 'final_evaluation.txt'), 'w') as f:
                f.write(HEADER + 'Env seed 0  10  6610.54 166.56 348.8 22.3 65.2 0.36 89.17 1000.0 nan\n')
            if published:
                shutil.copytree(path, os.path.join(self.results, env, algo, 'seed0'))
        return path

    def layers(self, *args):
        return subprocess.run([sys.executable, SCRIPT, 'layers', '--tla-train', self.tla_train, '--results-dir',
                               self.results] + list(args), capture_output=True, text=True, timeout=60)

    def calls_made(self):
        if not os.path.exists(self.calls):
            return []
        with open(self.calls) as f:
            return f.read().splitlines()

    def test_a_finished_run_gets_both_layers_once_and_its_results_the_tables(self):
        run = self.run_dir('HalfCheetah-v2', 'tla')
        done = self.layers(run)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        self.assertEqual(self.calls_made(), ['--eval-only %s --set eval_gate=open' % run,
                                             '--eval-only %s --set eval_gate=closed' % run])
        self.assertRegex(done.stdout, r'HalfCheetah-v2/tla/seed0 +6610\.54 ± 166\.56 +7807\.60 ± 1\.00 +6423\.41 ± 1\.00')
        for gate in ('open', 'closed'):
            with open(os.path.join(run, 'evaluation_gate_%s.txt' % gate)) as a, \
                    open(os.path.join(self.results, 'HalfCheetah-v2', 'tla', 'seed0', 'evaluation_gate_%s.txt' % gate)) as b:
                self.assertEqual(a.read(), b.read())
        self.assertEqual(self.layers(run).returncode, 0)
        self.assertEqual(len(self.calls_made()), 2, 'tables already made are read, not made again')
        self.assertEqual(self.layers(run, '--again').returncode, 0)
        self.assertEqual(len(self.calls_made()), 4)

    def test_runs_it_cannot_evaluate_are_named_and_the_others_go_on(self):
        td3 = self.run_dir('Ant-v2', 'td3')
        going = self.run_dir('Walker2d-v2', 'tla', finished=False)
        broken = self.run_dir('broken', 'tla')
        alone = self.run_dir('Hopper-v2', 'tla', published=False)
        done = self.layers(td3, going, broken, alone)
        self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
        self.assertIn('%s: algo is td3; only a TLA run has two layers to hold apart' % td3, done.stdout)
        self.assertIn('%s: not a finished run (no final_evaluation.txt)' % going, done.stdout)
        self.assertIn('eval_gate=open failed (exit 3): tla_train: no weights in %s' % broken, done.stdout)
        self.assertIn("Hopper-v2/tla/seed0: %s holds no results of this run (its final_evaluation.txt is not the "
                      "run's); the tables stay in the run directory" % self.results, done.stdout)
        self.assertTrue(os.path.exists(os.path.join(alone, 'evaluation_gate_closed.txt')))

    def test_a_config_that_is_not_a_mapping_is_named_and_the_others_go_on(self):
        not_yaml = self.run_dir('Hopper-v2', 'tla')
        with open(os.path.join(not_yaml, 'config.yaml'), 'w') as f:
            f.write('algo: [\n')
        a_list = self.run_dir('Walker2d-v2', 'tla')
        with open(os.path.join(a_list, 'config.yaml'), 'w') as f:
            f.write('- algo\n')
        good = self.run_dir('Ant-v2', 'tla')
        done = self.layers(not_yaml, a_list, good)
        self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
        self.assertNotIn('Traceback', done.stderr)
        self.assertIn('%s: its config cannot be read: %s/config.yaml: not YAML' % (not_yaml, not_yaml), done.stdout)
        self.assertIn('%s: its config cannot be read: %s/config.yaml: expected a mapping of config keys' % (
            a_list, a_list), done.stdout)
        self.assertRegex(done.stdout, r'Ant-v2/tla/seed0 +6610\.54')

    def test_a_run_a_campaign_holds_is_left_to_it(self):
        run = self.run_dir('Hopper-v2', 'tla')
        lock = rd.take_lock(run)
        try:
            done = self.layers(run, os.path.join(self.root, 'nowhere'))
        finally:
            os.close(lock)
        self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
        self.assertIn('%s: a campaign holds this run' % run, done.stdout)
        self.assertIn('%s: no such run directory' % os.path.join(self.root, 'nowhere'), done.stdout)
        self.assertEqual(self.calls_made(), [])

    def test_a_timeout_that_is_not_positive_is_refused(self):
        done = self.layers(self.run_dir('Hopper-v2', 'tla'), '--timeout', '-1')
        self.assertEqual(done.returncode, 2, done.stdout + done.stderr)
        self.assertIn('--timeout: expected seconds > 0, got -1', done.stderr)
        self.assertEqual(self.calls_made(), [])

    def test_the_tables_go_only_beside_the_same_runs_results(self):
        # results of another run of the same name (another spec's, or the repository's)
        run = self.run_dir('Hopper-v2', 'tla')
        other = os.path.join(self.results, 'Hopper-v2', 'tla', 'seed0', 'final_evaluation.txt')
        with open(other, 'w') as f:
            f.write(HEADER + 'Hopper-v2 seed 0  10  3251.04 10.0 325.6 251.0 65.1 0.2 9.0 918.5 nan\n')
        done = self.layers(run)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        self.assertIn('holds no results of this run', done.stdout)
        self.assertFalse(os.path.exists(os.path.join(os.path.dirname(other), 'evaluation_gate_open.txt')))


if __name__ == '__main__':
    unittest.main()
