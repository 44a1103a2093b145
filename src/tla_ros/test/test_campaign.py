#!/usr/bin/env python3
"""scripts/campaign on a spec of four short runs (the tabular agent on a gridworld and TLA on
Pendulum), two at a time: every run finishes and its small files reach the results directory; a
campaign killed mid-run (SIGKILL, its runs with it) and started again skips what finished, goes on
with the rest from their checkpoints, and ends on the same files as the campaign never stopped
(a TLA run's layers alone among them);
a bad spec ends with exit status 2. No ROS master needed."""
import csv
import filecmp
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts', 'campaign')
SPEC = '''name: test
groups:
  - envs: [Gridworld-Slalom]
    algos: [tla_tabular]
    seeds: 2
    overrides: {steps: 6000, eval_frequency: 1000}
  - envs: [Pendulum-v1]
    algos: [tla]
    seeds: [3, 4]
    overrides: {steps: 3000, start_steps: 300, eval_frequency: 500, eval_episodes: 2, hidden: [64, 64], batch_size: 64}
'''
RUNS = ['Gridworld-Slalom/tla_tabular/seed0', 'Gridworld-Slalom/tla_tabular/seed1', 'Pendulum-v1/tla/seed3',
        'Pendulum-v1/tla/seed4']
FILES = ['config.yaml', 'progress.csv', 'final_evaluation.txt', 'episodes.csv']
LAYERS = ['evaluation_gate_open.txt', 'evaluation_gate_closed.txt']  # a TLA run's layers alone


def result_files(run):
    return FILES + (LAYERS if '/tla/' in run else [])


class Campaign(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='tla_campaign_test_')
        self.spec = os.path.join(self.root, 'spec.yaml')
        with open(self.spec, 'w') as f:
            f.write(SPEC)

    def tearDown(self):
        shutil.rmtree(self.root, ignore_errors=True)

    def campaign(self, name, *extra):
        return subprocess.Popen([sys.executable, SCRIPT, self.spec, '--runs-dir', os.path.join(self.root, name, 'runs'),
                                 '--results-dir', os.path.join(self.root, name, 'results')] + list(extra),
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)

    def test_runs_stops_and_goes_on(self):
        straight = self.campaign('straight')
        out = straight.communicate(timeout=600)[0]
        self.assertEqual(straight.returncode, 0, out)
        for run in RUNS:
            for name in result_files(run):
                self.assertTrue(os.path.exists(os.path.join(self.root, 'straight', 'results', run, name)), run + name)
            self.assertFalse(os.path.exists(os.path.join(self.root, 'straight', 'results', run, 'weights')))
        self.check_report(os.path.join(self.root, 'straight', 'results'))

        stopped = self.campaign('stopped')
        first = os.path.join(self.root, 'stopped', 'runs', 'Pendulum-v1', 'tla', 'seed3', 'resume', 'step_1000',
                             'MANIFEST')
        deadline = time.time() + 300
        while not os.path.exists(first) and time.time() < deadline:
            time.sleep(0.02)
        self.assertTrue(os.path.exists(first), 'the Pendulum run made no checkpoint')
        stopped.send_signal(signal.SIGKILL)
        stopped.wait()
        stopped.stdout.close()
        self.assertFalse(os.path.exists(os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(first))),
                                                     'final_evaluation.txt')), 'the run ended before the kill')
        time.sleep(1.0)  # its runs end with it (SIGTERM when the campaign's process ends)
        again = self.campaign('stopped')
        out = again.communicate(timeout=600)[0]
        self.assertEqual(again.returncode, 0, out)
        self.assertIn('2 finished, 2 to run', out)
        # The killed process keeps its history row, marked so, and the run's history starts at step 0.
        with open(os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(first))), 'campaign_history.csv')) as f:
            history = list(csv.DictReader(f))
        self.assertEqual([row['exit_status'] for row in history], ['killed', '0'], history)
        self.assertEqual(history[0]['from_step'], '0')
        self.assertGreater(int(history[1]['from_step']), 0)
        for run in RUNS:
            for name in result_files(run):
                a = os.path.join(self.root, 'straight', 'results', run, name)
                b = os.path.join(self.root, 'stopped', 'results', run, name)
                self.assertTrue(filecmp.cmp(a, b, shallow=False), run + '/' + name + ' differs')

    def check_report(self, results):
        """campaign report from the results alone: a row per env and algorithm with its seeds, the
        paper's value beside Pendulum's TLA, the same bytes when made again."""
        texts = []
        for name in ('a.md', 'b.md'):
            out = os.path.join(self.root, name)
            done = subprocess.run([sys.executable, SCRIPT, 'report', '--results-dir', results, '--out', out,
                                   '--plots', os.path.join(self.root, 'plots')], capture_output=True, text=True)
            self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
            with open(out) as f:
                texts.append(f.read())
        self.assertEqual(texts[0], texts[1])
        self.assertIn('## Gridworld-Slalom', texts[0])
        self.assertIn('| `tla_tabular` | 0 1 |', texts[0])
        self.assertIn('| `tla` | 3 4 |', texts[0])
        self.assertIn('-154.92', texts[0])  # the paper's Pendulum TLA return
        self.assertTrue(os.path.exists(os.path.join(self.root, 'plots', 'Pendulum-v1.png')))

    def test_spot_check_compares_the_graph_with_tla_train(self):
        """spot-check: the graph and tla_train agree on a short Pendulum run; when tla_train's
        episodes are altered (a wrapper changes one return), it says so and exits with 1."""
        with open(self.spec, 'w') as f:
            f.write(SPEC.split('  - envs: [Pendulum-v1]')[0].split('groups:')[0] + 'groups:\n  - envs: [Pendulum-v1]'
                    + SPEC.split('  - envs: [Pendulum-v1]')[1])
        command = [sys.executable, SCRIPT, 'spot-check', self.spec, '--steps', '1200', '--results-dir',
                   os.path.join(self.root, 'results')]
        done = subprocess.run(command + ['--work-dir', os.path.join(self.root, 'same')], capture_output=True,
                              text=True, timeout=600)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        self.assertIn('Pendulum-v1/tla/seed3, 1200 steps: the graph and tla_train agree bit for bit', done.stdout)
        with open(os.path.join(self.root, 'results', 'Pendulum-v1', 'spot_check.txt')) as f:
            self.assertIn('same episodes and final weights, bit for bit', f.read())
        altered = os.path.join(self.root, 'altered_tla_train')
        with open(altered, 'w') as f:
            f.write('#!/bin/sh\nset -e\n"%s" "$@"\nwhile [ $# -gt 0 ]; do [ "$1" = --run-dir ] && dir="$2"; shift; done\n'
                    'sed -i "3s/,-/,-1/" "$dir/episodes.csv"\n' % self.tla_train())
        os.chmod(altered, 0o755)
        done = subprocess.run(command + ['--work-dir', os.path.join(self.root, 'altered'), '--tla-train', altered],
                              capture_output=True, text=True, timeout=600)
        self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
        self.assertIn('DIFFERS: episodes.csv', done.stdout)
        self.assertIn('line 3 differs', done.stdout)
        with open(os.path.join(self.root, 'results', 'Pendulum-v1', 'spot_check.txt')) as f:
            self.assertIn('they differ: episodes.csv', f.read())

    def tla_train(self):
        found = shutil.which('tla_train')
        return found or os.path.join(os.path.dirname(SCRIPT), '..', '..', '..', 'devel', 'lib', 'tla_core', 'tla_train')

    def test_the_committed_results_md_is_the_report_of_results(self):
        """docs/results.md is what `campaign report` makes of the committed results/, byte for byte
        (so a commit of new results comes with the regenerated file)."""
        workspace = os.path.normpath(os.path.join(os.path.dirname(SCRIPT), '..', '..', '..'))
        out = os.path.join(self.root, 'docs', 'results.md')
        os.makedirs(os.path.dirname(out))
        done = subprocess.run([sys.executable, SCRIPT, 'report', '--results-dir', os.path.join(workspace, 'results'),
                               '--out', out, '--plots', os.path.join(self.root, 'docs', 'plots', 'results')],
                              capture_output=True, text=True, timeout=300)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        with open(out) as f, open(os.path.join(workspace, 'docs', 'results.md')) as g:
            self.assertEqual(f.read(), g.read(), 'docs/results.md is not the report of results/: '
                             'run `rosrun tla_ros campaign report`')

    def test_only_takes_the_runs_its_globs_match(self):
        dry = self.campaign('only', '--only', 'Pendulum-v1/*/seed4', 'Gridworld*/seed0', '--dry-run')
        out = dry.communicate(timeout=60)[0]
        self.assertEqual(dry.returncode, 0, out)
        self.assertIn('2 runs, 0 finished, 2 to run', out)
        listed = [line.split(':')[0].strip() for line in out.splitlines() if line.startswith('  ')]
        self.assertEqual(listed, ['Gridworld-Slalom/tla_tabular/seed0', 'Pendulum-v1/tla/seed4'])
        bad = self.campaign('only', '--only', 'Pendulum-v1/*', 'Hopper*', '--dry-run')
        out = bad.communicate(timeout=60)[0]
        self.assertEqual(bad.returncode, 2, out)
        self.assertIn("--only: no run of %s matches 'Hopper*'" % self.spec, out)

    def test_several_specs_make_one_queue(self):
        """Two specs run as one queue: the first spec's runs, then the second's (in each, the runs
        that have begun first), each in the spec's own directory under --runs-dir; two specs of one name, a run in two specs, several specs
        for Slurm, and a --runs-dir that holds a one-spec campaign's runs are refused."""
        other = os.path.join(self.root, 'other.yaml')
        with open(other, 'w') as f:
            f.write('name: other\ngroups:\n  - envs: [Gridworld-Straight]\n    algos: [q]\n    seeds: 1\n'
                    '    overrides: {steps: 3000, eval_frequency: 1000}\n')
        runs, results = os.path.join(self.root, 'two', 'runs'), os.path.join(self.root, 'two', 'results')
        command = [sys.executable, SCRIPT, other, self.spec, '--runs-dir', runs, '--results-dir', results,
                   '--only', 'Gridworld*/seed0']
        dry = subprocess.run(command + ['--dry-run'], capture_output=True, text=True, timeout=60)
        self.assertEqual(dry.returncode, 0, dry.stdout + dry.stderr)
        listed = [line.split(':')[0].strip() for line in dry.stdout.splitlines() if line.startswith('  ')]
        self.assertEqual(listed, ['Gridworld-Straight/q/seed0', 'Gridworld-Slalom/tla_tabular/seed0'])
        self.assertIn('other: 1 runs, 0 finished, 1 to run', dry.stdout)
        self.assertIn('test: 1 runs, 0 finished, 1 to run', dry.stdout)
        # in a spec, a run that has begun goes on before one that starts; the specs keep their order
        begun = os.path.join(runs, 'test', 'Gridworld-Slalom', 'tla_tabular', 'seed1')
        os.makedirs(begun)
        open(os.path.join(begun, 'config.yaml'), 'w').close()
        dry = subprocess.run(command[:-1] + ['Gridworld*', '--dry-run'], capture_output=True, text=True, timeout=60)
        listed = [line.strip() for line in dry.stdout.splitlines() if line.startswith('  ')]
        self.assertEqual(listed, ['Gridworld-Straight/q/seed0: start',
                                  'Gridworld-Slalom/tla_tabular/seed1: resume from step 0',
                                  'Gridworld-Slalom/tla_tabular/seed0: start'])
        shutil.rmtree(begun)
        done = subprocess.run(command + ['--jobs', '2'], capture_output=True, text=True, timeout=300)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        for spec, run in (('other', 'Gridworld-Straight/q/seed0'), ('test', 'Gridworld-Slalom/tla_tabular/seed0')):
            self.assertTrue(os.path.exists(os.path.join(runs, spec, run, 'final_evaluation.txt')), spec)
            self.assertTrue(os.path.isdir(os.path.join(runs, spec, 'bin')), spec)
            self.assertTrue(os.path.exists(os.path.join(results, run, 'final_evaluation.txt')), run)
        again = subprocess.run(command, capture_output=True, text=True, timeout=60)
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        self.assertIn('campaign: other, test: all runs done', again.stdout)
        # the spec given twice, a second spec that holds a run of the first, and Slurm with two
        twin = os.path.join(self.root, 'twin.yaml')
        with open(twin, 'w') as f:
            f.write(SPEC.replace('name: test', 'name: twin'))
        # and a run that a one-spec campaign made in the --runs-dir itself, which this one would start again
        os.makedirs(os.path.join(self.root, 'one', 'Gridworld-Slalom', 'tla_tabular', 'seed1'))
        for specs, extra, message in (([self.spec, self.spec], [], 'are both named test'),
                                      ([self.spec, twin], [], 'is in %s and in %s' % (self.spec, twin)),
                                      ([other, self.spec], ['--backend', 'slurm'], '--backend slurm: one spec at a time'),
                                      ([other, self.spec], ['--runs-dir', os.path.join(self.root, 'one')],
                                       'holds the run Gridworld-Slalom/tla_tabular/seed1 of a one-spec campaign')):
            bad = subprocess.run([sys.executable, SCRIPT] + specs + ['--dry-run', '--runs-dir', runs] + extra,
                                 capture_output=True, text=True, timeout=60)
            self.assertEqual(bad.returncode, 2, bad.stdout + bad.stderr)
            self.assertIn(message, bad.stderr)

    def test_threads_sets_how_each_run_updates(self):
        """--threads 1 starts a run with its updates on one thread (parallel_updates=false), also
        with --jobs 1, whose default is two threads; --threads 3 is refused."""
        for name, extra, one_thread in (('one', ['--jobs', '1', '--threads', '1'], True),
                                        ('two', ['--jobs', '1'], False)):
            done = self.campaign(name, '--only', 'Gridworld-Slalom/tla_tabular/seed0', *extra)
            out = done.communicate(timeout=300)[0]
            self.assertEqual(done.returncode, 0, out)
            with open(os.path.join(self.root, name, 'runs', 'Gridworld-Slalom', 'tla_tabular', 'seed0',
                                   'campaign.log')) as f:
                self.assertEqual('parallel_updates=false' in f.readline(), one_thread, name)
        bad = self.campaign('bad', '--threads', '3', '--dry-run')
        out = bad.communicate(timeout=60)[0]
        self.assertEqual(bad.returncode, 2, out)
        self.assertIn('--threads', out)

    def test_the_shipped_specs_expand_into_runs(self):
        """Every spec in campaigns/ (the tiers, the labelled experiments) expands into runs, each with
        its config: a dry run on an empty results directory exits 0 and lists them all to start."""
        campaigns = os.path.normpath(os.path.join(os.path.dirname(SCRIPT), '..', 'campaigns'))
        specs = [n for n in sorted(os.listdir(campaigns)) if n.endswith('.yaml') and n != 'paper_results.yaml']
        self.assertIn('tier3.yaml', specs)
        for name in specs:
            dry = subprocess.run([sys.executable, SCRIPT, os.path.join(campaigns, name), '--dry-run',
                                  '--runs-dir', os.path.join(self.root, name), '--results-dir',
                                  os.path.join(self.root, 'no_results')], capture_output=True, text=True, timeout=60)
            self.assertEqual(dry.returncode, 0, name + ': ' + dry.stdout + dry.stderr)
            counted = re.search(r'(\d+) runs, 0 finished, (\d+) to run', dry.stdout)
            self.assertIsNotNone(counted, name + ': ' + dry.stdout)
            self.assertEqual(counted.group(1), counted.group(2), name)
            self.assertEqual(dry.stdout.count(': start'), int(counted.group(1)), name + ': ' + dry.stdout)

    def test_a_bad_spec_is_refused(self):
        for group, message in (('algos: [tla]\n    seeds: -1', 'seeds: expected a count >= 1'),
                               ('algos: [tla, td3-ea]\n    seeds: 1',
                                'algos: unknown td3-ea; expected some of tla, td3, td3_ea')):
            with open(self.spec, 'w') as f:
                f.write('groups:\n  - envs: [Pendulum-v1]\n    %s\n' % group)
            bad = self.campaign('bad')
            out = bad.communicate(timeout=60)[0]
            self.assertEqual(bad.returncode, 2, out)
            self.assertIn(message, out)

if __name__ == '__main__':
    unittest.main()
