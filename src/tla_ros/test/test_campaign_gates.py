#!/usr/bin/env python3
"""campaign gates (scripts/tla_campaign/gates.py) on a short real TLA run (Pendulum, tla_train):
the node graph's three evaluations (learned gate, held shut, held open) give the figures of
tla_train's tables, the held gates open no window or every one, the summary's means are those
of the windows gate_values found; a tla_train table that differs is named and exits 1, a
checkpoint is compared with the tables tla_train wrote beside it (with none before), inputs it cannot read (another
algorithm, an unfinished run, bad config values, missing weights, bad options) are named, an
evaluation past its timeout is stopped with its nodes, and it replaces only the directories it
made. Starts its own ROS masters (roslaunch -p)."""
import csv
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, '..', 'scripts', 'campaign')
SETTINGS = ['steps=1500', 'start_steps=500', 'eval_frequency=500', 'eval_episodes=2', 'hidden=[32, 32]',
            'batch_size=32']
ROW = re.compile(r'^(learned|closed|open) +(\d+) +(-?[\d.]+) ± ([\d.]+) +(.+?) +([\d.]+) +(\d+) +(-?[\d.]+) +'
                 r'(-?[\d.]+) +(-?[\d.]+|nan) +(-?[\d.]+)$', re.M)


def tla_train():
    found = shutil.which('tla_train')
    return found or os.path.join(HERE, '..', '..', '..', 'devel', 'lib', 'tla_core', 'tla_train')


class Gates(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = tempfile.mkdtemp(prefix='tla_gates_test_')
        cls.run_dir = os.path.join(cls.root, 'runs', 'Pendulum-v1', 'tla', 'seed0')
        command = [tla_train(), '--env', 'Pendulum-v1', '--algo', 'tla', '--seed', '0', '--run-dir', cls.run_dir]
        for setting in SETTINGS:
            command += ['--set', setting]
        done = subprocess.run(command, capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, done.stdout + done.stderr
        done = subprocess.run([sys.executable, SCRIPT, 'layers', cls.run_dir, '--tla-train', tla_train(), '--results-dir',
                               os.path.join(cls.root, 'results')], capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, done.stdout + done.stderr

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.root, ignore_errors=True)

    def gates(self, *args):
        return subprocess.run([sys.executable, SCRIPT, 'gates'] + list(args), capture_output=True, text=True,
                              timeout=600)

    def rows(self, text):
        return {m.group(1): m.groups() for m in ROW.finditer(text)}

    def test_the_graph_gives_tla_trains_figures_and_the_gates_values(self):
        out = os.path.join(self.root, 'final')
        done = self.gates(self.run_dir, '--out', out, '--max-action', '2')
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        rows = self.rows(done.stdout)
        self.assertEqual(sorted(rows), ['closed', 'learned', 'open'], done.stdout)
        with open(os.path.join(out, 'gates.txt')) as f:
            self.assertEqual(self.rows(f.read()), rows)
        tables = {'learned': 'final_evaluation.txt', 'closed': 'evaluation_gate_closed.txt',
                  'open': 'evaluation_gate_open.txt'}
        for gate, row in rows.items():
            self.assertEqual(row[1], '2')
            with open(os.path.join(self.run_dir, tables[gate])) as f:
                trainer_return = f.read().splitlines()[1].split()[-9]
            self.assertEqual(row[4], '%s same' % trainer_return, gate)
            self.assertEqual(row[2], trainer_return, gate)
            with open(os.path.join(out, gate, 'windows.csv'), newline='') as f:
                windows = list(csv.DictReader(f))
            self.assertEqual(int(row[6]), len(windows))
            opened = [w['open'] == '1' for w in windows]
            self.assertAlmostEqual(float(row[5]), 100.0 * sum(opened) / len(opened), places=1)
            chosen = [float(w['q_open'] if o else w['q_keep']) for w, o in zip(windows, opened)]
            self.assertAlmostEqual(float(row[7]), sum(chosen) / len(chosen), places=2)
            realized = sum(float(w['realized']) for w in windows) / len(windows)
            self.assertAlmostEqual(float(row[8]), realized, places=2)
            self.assertAlmostEqual(float(row[9]), sum(chosen) / len(chosen) / realized, places=3)
            gap = sum(float(w['q_open']) - float(w['q_keep']) for w in windows) / len(windows)
            self.assertAlmostEqual(float(row[10]), gap, places=2)
            self.assertTrue(os.path.exists(os.path.join(out, gate, 'evaluation.bag')))
        self.assertEqual(rows['closed'][5], '0.0', 'the gate held shut opens no window')
        self.assertEqual(rows['open'][5], '100.0', 'the gate held open opens every window')

    def test_a_tla_train_table_that_differs_is_named(self):
        run = os.path.join(self.root, 'altered', 'Pendulum-v1', 'tla', 'seed0')
        shutil.copytree(self.run_dir, run, ignore=shutil.ignore_patterns('checkpoints', 'replay*', 'gates'))
        path = os.path.join(run, 'evaluation_gate_open.txt')
        with open(path) as f:
            header, row = f.read().splitlines()[:2]
        fields = row.split()
        fields[-4] = '%.4f' % (float(fields[-4]) + 0.5)  # the jerk, a figure other than the return
        with open(path, 'w') as f:
            f.write(header + '\n' + ' '.join(fields) + '\n')
        done = self.gates(run, '--out', os.path.join(self.root, 'altered_out'), '--max-action', '2')
        self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
        rows = self.rows(done.stdout)
        self.assertTrue(rows['open'][4].endswith('DIFFERS'), done.stdout)
        self.assertTrue(rows['learned'][4].endswith('same'), done.stdout)
        self.assertRegex(done.stdout, r"gate open: the graph's .* differ in jerk \([\d.]+ against [\d.]+\)\n")

    def test_a_checkpoint_is_compared_with_the_tables_tla_train_wrote_beside_it(self):
        checkpoint = os.path.join(self.run_dir, 'checkpoints', 'step_1000')
        self.assertTrue(os.path.isdir(checkpoint), os.listdir(os.path.dirname(checkpoint)))
        args = [self.run_dir, '--weights', checkpoint, '--episodes', '1', '--max-action', '2']
        done = self.gates(*args)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        rows = self.rows(done.stdout)
        self.assertEqual([rows[g][4] for g in ('learned', 'closed', 'open')], ['none'] * 3, done.stdout)
        out = os.path.join(self.run_dir, 'gates', 'step_1000')
        self.assertTrue(os.path.exists(os.path.join(out, 'gates.txt')))
        for gate in ('learned', 'closed', 'open'):
            evaluated = subprocess.run([tla_train(), '--eval-only', self.run_dir, '--weights', checkpoint, '--episodes',
                                        '1', '--set', 'eval_gate=' + gate], capture_output=True, text=True, timeout=600)
            self.assertEqual(evaluated.returncode, 0, evaluated.stdout + evaluated.stderr)
        done = self.gates(*args)  # made again: the earlier directories are replaced
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        rows = self.rows(done.stdout)
        for gate in ('learned', 'closed', 'open'):
            self.assertRegex(rows[gate][4], r'^-?[\d.]+ same$', done.stdout)
        self.assertEqual(sorted(n for n in os.listdir(out) if not n.startswith('.')), ['closed', 'gates.txt', 'learned',
                                                                                       'open'])

    def test_an_evaluation_past_its_timeout_is_stopped_with_its_nodes(self):
        out = os.path.join(self.root, 'timeout')
        # more episodes than the timeout lets the graph run, a timeout that lets its nodes start
        done = self.gates(self.run_dir, '--out', out, '--max-action', '2', '--episodes', '5000', '--timeout', '30')
        self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
        self.assertIn("gate learned: the graph's evaluation took more than 30 s; stopped (see %s)"
                      % os.path.join(out, 'learned.failed', 'roslaunch.log'), done.stderr)
        with open(os.path.join(out, 'learned.failed', 'roslaunch.log')) as f:
            started = dict(re.findall(r'process\[(\S+)\]: started with pid \[(\d+)\]', f.read()))
        self.assertIn('tla/manager-2', started, 'the nodes had started')
        left = [name for name, pid in started.items() if os.path.exists('/proc/%s' % pid)]
        self.assertEqual(left, [], 'no process of the launch is left')
        self.assertFalse(os.path.exists(os.path.join(out, 'learned')))

    def test_it_replaces_only_what_it_made(self):
        run = os.path.join(self.root, 'danger', 'open')  # a run directory named like a gate's
        shutil.copytree(self.run_dir, run, ignore=shutil.ignore_patterns('checkpoints', 'gates'))
        for out in (os.path.dirname(run), run, os.path.join(run, 'weights')):
            done = self.gates(run, '--out', out, '--max-action', '2')
            self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
            self.assertIn('--out %s: its gate directories (learned, closed, open) would hold' % out, done.stderr)
        self.assertTrue(os.path.exists(os.path.join(run, 'weights', 'gate.bin')))
        mine = os.path.join(self.root, 'mine')
        os.makedirs(os.path.join(mine, 'closed'))
        with open(os.path.join(mine, 'closed', 'notes.txt'), 'w') as f:
            f.write('kept\n')
        done = self.gates(self.run_dir, '--out', mine, '--max-action', '2')
        self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
        self.assertIn('%s is there and was not made by campaign gates' % os.path.join(mine, 'closed'), done.stderr)
        with open(os.path.join(mine, 'closed', 'notes.txt')) as f:
            self.assertEqual(f.read(), 'kept\n')
        self.assertEqual(os.listdir(mine), ['closed'], 'refused before any evaluation')

    def test_inputs_it_cannot_read_are_named(self):
        td3 = os.path.join(self.root, 'td3run')
        os.makedirs(os.path.join(td3, 'weights'))
        with open(os.path.join(td3, 'config.yaml'), 'w') as f:
            f.write('algo: td3\n')
        for name in ('final_evaluation.txt', 'weights/slow.bin', 'weights/fast.bin', 'weights/gate.bin'):
            open(os.path.join(td3, name), 'w').close()
        unfinished = os.path.join(self.root, 'unfinished')
        os.makedirs(unfinished)
        shutil.copy(os.path.join(self.run_dir, 'config.yaml'), unfinished)
        done = self.gates(td3, unfinished, os.path.join(self.root, 'nowhere'))
        self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
        self.assertIn("algo is 'td3'; gates reads a TLA run", done.stderr)
        self.assertIn('unfinished: not a finished run (no final_evaluation.txt)', done.stderr)
        self.assertIn('nowhere: no such run directory', done.stderr)
        done = self.gates(self.run_dir)  # Pendulum's config charges a consistency penalty
        self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
        self.assertIn('consistency_penalty is 1, which is charged per unit of |a - a_slow| / max_action: give '
                      '--max-action', done.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.run_dir, 'gates', 'weights')), 'refused before any evaluation')
        bad = os.path.join(self.root, 'bad', 'Pendulum-v1', 'tla', 'seed0')
        shutil.copytree(self.run_dir, bad, ignore=shutil.ignore_patterns('checkpoints', 'gates'))
        with open(os.path.join(self.run_dir, 'config.yaml')) as f:
            config = f.read()
        for line, message in (('consistency_penalty: [1]', 'config.yaml: consistency_penalty is [1], expected a number'),
                              ('eval_episodes: abc', "config.yaml: eval_episodes is 'abc', expected a whole number >= 1"),
                              ('eval_episodes: 2.5', 'config.yaml: eval_episodes is 2.5, expected a whole number >= 1')):
            key = line.split(':')[0]
            with open(os.path.join(bad, 'config.yaml'), 'w') as f:
                f.write(re.sub(r'^%s:.*$' % key, line, config, flags=re.M))
            done = self.gates(bad, '--max-action', '2')
            self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
            self.assertIn(message, done.stderr)
            self.assertNotIn('Traceback', done.stderr)
        done = self.gates(unfinished, '--weights', os.path.join(self.root, 'nowhere'))
        self.assertEqual(done.returncode, 1)
        self.assertIn('no slow.bin, fast.bin, gate.bin', done.stderr)
        for args, message in ((['--episodes', '0'], '--episodes: expected a number >= 1'),
                              (['--timeout', '0'], '--timeout: expected seconds > 0'),
                              (['--max-action', '-2'], '--max-action: expected a number > 0'),
                              ([self.run_dir, '--weights', self.run_dir], '--weights: the weights of one run')):
            done = self.gates(self.run_dir, *args)
            self.assertEqual(done.returncode, 2, done.stdout + done.stderr)
            self.assertIn(message, done.stderr)


if __name__ == '__main__':
    unittest.main()
