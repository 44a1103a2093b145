#!/usr/bin/env python3
"""The campaign report's comparisons with the paper (scripts/tla_campaign/report.py): the Δσ cell
when the paper's std is 0, the paper's jerk less its code's start at -100, the AUC left out at a
budget other than the paper's, a metric some seeds lack, the summary table, and process-hours
against machine-hours. No ROS master needed."""
import contextlib
import csv
import io
import os
import shutil
import sys
import tempfile
import unittest

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts'))
from tla_campaign import report  # noqa: E402

COLUMNS = ['total_steps', 'return_mean', 'return_std', 'length', 'decisions', 'slow_steps', 'fast_steps',
           'action_repetition', 'jerk', 'macs', 'auc']
HISTORY = ['started_utc', 'seconds', 'exit_status', 'from_step', 'commit', 'host', 'cpu', 'isa',
           'openblas_coretype', 'backend']


def write_run(root, env, algo, seed, steps, final, history=(), host='vm'):
    run_dir = os.path.join(root, env, algo, 'seed%d' % seed)
    os.makedirs(run_dir)
    with open(os.path.join(run_dir, 'config.yaml'), 'w') as f:
        yaml.safe_dump({'env': env, 'algo': algo, 'seed': seed, 'steps': steps}, f)
    with open(os.path.join(run_dir, 'progress.csv'), 'w', newline='') as f:
        writer = csv.DictWriter(f, COLUMNS)
        writer.writeheader()
        writer.writerow(dict({c: '0' for c in COLUMNS}, total_steps=steps, **final))
    with open(os.path.join(run_dir, 'final_evaluation.txt'), 'w') as f:
        f.write('final\n')
    if history:
        with open(os.path.join(run_dir, 'campaign_history.csv'), 'w', newline='') as f:
            writer = csv.DictWriter(f, HISTORY)
            writer.writeheader()
            for started, seconds, from_step in history:
                writer.writerow({'started_utc': started, 'seconds': seconds, 'exit_status': '0', 'from_step': from_step,
                                 'commit': 'abc', 'host': host, 'cpu': 'cpu', 'isa': 'avx2', 'openblas_coretype': '',
                                 'backend': 'local'})
    return run_dir


class Report(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='tla_report_test_')

    def tearDown(self):
        shutil.rmtree(self.root, ignore_errors=True)

    def test_a_paper_std_of_0_is_compared_at_the_decimals_the_paper_printed(self):
        outside = []
        ref = {'return': 0, 'return_std': 0}
        self.assertEqual(report.distance_text([-0.01, -0.02], ref, 'td3', '%.2f', outside), '=')
        self.assertEqual(report.distance_text([0.0], ref, 'td3', '%.2f', outside), '=')
        self.assertEqual(outside, [])
        self.assertEqual(report.distance_text([1000.0, 939.6], {'return': 1000, 'return_std': 0}, 'tla', '%.2f',
                                              outside), '≠')
        self.assertEqual(len(outside), 1)
        self.assertIn('969.80 against 1000.00', outside[0])
        # a difference the paper's two decimals would show is outside
        self.assertEqual(report.distance_text([9359.8], {'return': 9359.82, 'return_std': 0}, 'td3', '%.2f', []), '≠')
        self.assertEqual(report.distance_text([90.0], {'return': 93.88, 'return_std': 0.75}, 'tla', '%.2f', []),
                         '-5.2')
        self.assertEqual(report.distance_text([], {'return': 1, 'return_std': 1}, 'tla', '%.2f', []), '-')

    def test_the_paper_jerk_is_also_given_without_its_start_at_minus_100(self):
        self.assertEqual(report.paper_jerk_text({'jerk': 1.02, 'length': 200}, '%.3f'), '1.020 (0.520)')
        self.assertEqual(report.paper_jerk_text({'jerk': 0.1, 'length': 999}, '%.3f'), '0.100 (0.000)')
        self.assertEqual(report.paper_jerk_text({'jerk': 0.25}, '%.3f'), '0.250')
        self.assertEqual(report.paper_jerk_text({}, '%.3f'), '-')

    def test_the_shipped_paper_results_give_every_env_its_budget(self):
        with open(report.PAPER) as f:
            paper = yaml.safe_load(f)
        for env, cells in paper.items():
            self.assertIn('steps', cells, env)
            for algo, cell in cells.items():
                if algo != 'steps' and 'length' in cell:
                    self.assertGreater(cell['length'], 100, env + ' ' + algo)

    def test_the_auc_is_set_beside_the_paper_only_at_the_paper_budget(self):
        paper = {'steps': 1000000, 'td3': {'return': 1000, 'return_std': 0, 'auc': 0.97}}
        write_run(self.root, 'Short', 'td3', 0, 100000, {'return_mean': '1000', 'auc': '0.731'})
        write_run(self.root, 'Full', 'td3', 0, 1000000, {'return_mean': '1000', 'auc': '0.950'})
        found = report.collect(self.root)
        short = '\n'.join(report.env_section('Short', found['Short'], paper, self.root, '', self.root))
        full = '\n'.join(report.env_section('Full', found['Full'], paper, self.root, '', self.root))
        self.assertIn('| 0.731 | - |', short)
        self.assertIn("the paper's is for 1,000,000 training steps and these runs train 100,000", short)
        self.assertIn('| 0.950 | 0.970 |', full)
        self.assertNotIn('training steps', full)
        # a run whose config does not record its steps is not compared either
        os.remove(os.path.join(write_run(self.root, 'Unknown', 'td3', 0, 5, {'auc': '0.5'}), 'config.yaml'))
        unknown = '\n'.join(report.env_section('Unknown', report.collect(self.root)['Unknown'], paper, self.root, '',
                                               self.root))
        self.assertIn('| 0.500 | - |', unknown)
        self.assertIn('a number their config does not record', unknown)

    def test_a_metric_some_seeds_lack_says_how_many_it_averages(self):
        write_run(self.root, 'Env', 'tla', 0, 1000, {'return_mean': '1', 'auc': 'nan'})
        write_run(self.root, 'Env', 'tla', 1, 1000, {'return_mean': '3', 'auc': '0.5'})
        write_run(self.root, 'Env', 'tla', 2, 1000, {'return_mean': '5', 'auc': '-nan'})
        found = report.collect(self.root)
        text = '\n'.join(report.env_section('Env', found['Env'], {}, self.root, '', self.root))
        self.assertIn('| 3.00 ± 1.63 |', text)  # population std of 1, 3, 5
        self.assertIn('| 0.500 (1 of 3 seeds) |', text)

    def test_the_summary_gives_each_env_a_row_and_bolds_a_return_outside_the_paper_std(self):
        write_run(self.root, 'Hopper-v2', 'tla', 0, 1000, {'return_mean': '2000'})
        write_run(self.root, 'Hopper-v2', 'tla', 1, 1000, {'return_mean': '3000'})
        write_run(self.root, 'Hopper-v2', 'td3', 0, 1000, {'return_mean': '3400'})
        write_run(self.root, 'Pendulum-v1', 'td3_ea', 0, 1000, {'return_mean': '-150'})
        write_run(self.root, 'Pendulum-v1', 'td3', 0, 1000, {'return_mean': '-0.004'})
        paper = {'Hopper-v2': {'steps': 1000, 'tla': {'return': 3458.22, 'return_std': 117.92},
                               'td3': {'return': 3439.12, 'return_std': 120.98}},
                 'Pendulum-v1': {'steps': 30000, 'td3': {'return': 0, 'return_std': 0}}}
        lines = report.summary_section(report.collect(self.root), paper, self.root)
        self.assertIn('| env | steps | `tla` | `td3` | `td3_ea` |', lines)
        # the paper's order of envs; a mean of 2500 is 8.1 of the paper's std below 3458.22; a
        # budget that is not the paper's says so
        pendulum = '| [Pendulum-v1](#pendulum-v1) | 1k (paper: 30k) | - | 0.00 (=, 1 seed) | -150.00 (1 seed) |'
        hopper = '| [Hopper-v2](#hopper-v2) | 1k | **2500.00 (-8.1σ, 2 seeds)** | 3400.00 (-0.3σ, 1 seed) | - |'
        self.assertIn(pendulum, lines)
        self.assertIn(hopper, lines)
        self.assertLess(lines.index(pendulum), lines.index(hopper))
        self.assertEqual([report.steps_text(s) for s in (30000, 1000000, 2500, 2000000, None)],
                         ['30k', '1M', '2500', '2M', '?'])
        # a seed without a return is counted out; a heading's anchor as GitHub makes it
        write_run(self.root, 'Hopper-v2', 'td3', 1, 1000, {'return_mean': 'nan'})
        with open(os.path.join(self.root, 'READING.md'), 'w') as f:
            f.write('**Reading across the envs.** Hopper falls short.\n')
        lines = report.summary_section(report.collect(self.root), paper, self.root)
        self.assertEqual(lines[-2], '**Reading across the envs.** Hopper falls short.')
        self.assertIn('| [Hopper-v2](#hopper-v2) | 1k | **2500.00 (-8.1σ, 2 seeds)** | 3400.00 (-0.3σ, 1 of 2 seeds) '
                      '| - |', lines)
        self.assertEqual(report.heading_anchor('Hopper-v2-lr3e-4.5 (x)'), 'hopper-v2-lr3e-45-x')

    def test_each_layer_alone_is_set_beside_the_learned_gate(self):
        header = 'run  episodes  return  (std)  decisions  fast_steps  repeat_%  jerk  MMACs  length  AUC\n'
        for seed in (0, 1):
            run_dir = write_run(self.root, 'Env', 'tla', seed, 1000, {'return_mean': '3147.32', 'return_std': '1350.55',
                                                                     'length': '789.8'})
            if seed == 0:  # seed 1 has not been through `campaign layers`
                for gate, figures in (('open', '2192.20 2071.86 536.00 536.00 1.71 0.3266 88.801 536.0 nan'),
                                      ('closed', '704.66 184.76 48.90 0.00 85.71 0.0408 8.108 342.3 nan')):
                    with open(os.path.join(run_dir, 'evaluation_gate_%s.txt' % gate), 'w') as f:
                        f.write(header + 'Env tla seed 0, gate %s  10  %s\n' % (gate, figures))
        text = '\n'.join(report.env_section('Env', report.collect(self.root)['Env'], {}, self.root, '', self.root))
        self.assertIn('| 0 | 3147.32 ± 1350.55 (789.8 steps) | 2192.20 ± 2071.86 (536.0 steps) | '
                      '704.66 ± 184.76 (342.3 steps) |', text)
        self.assertNotIn('| 1 | 3147.32', text)
        # a table that is not one row of figures: its seed is left out, and named
        bad = os.path.join(self.root, 'Env', 'tla', 'seed0', 'evaluation_gate_open.txt')
        with open(bad, 'w') as f:
            f.write(header + 'Env tla seed 0, gate open  10  2192.20\n')
        stderr = io.StringIO()
        with contextlib.redirect_stderr(stderr):
            text = '\n'.join(report.env_section('Env', report.collect(self.root)['Env'], {}, self.root, '', self.root))
        self.assertNotIn('Each layer of TLA alone', text)
        self.assertIn('evaluation_gate_open.txt: expected a header and one row of 10 figures', stderr.getvalue())

    def test_machine_hours_count_runs_side_by_side_once(self):
        # two runs side by side for an hour, then one alone for half an hour after a gap
        write_run(self.root, 'Env', 'tla', 0, 1000, {'return_mean': '1'},
                  [('2026-01-01T00:00:00Z', 3600, 0), ('2026-01-01T02:00:00Z', 1800, 500)])
        write_run(self.root, 'Env', 'td3', 0, 1000, {'return_mean': '1'}, [('2026-01-01T00:30:00Z', 1800, 0)])
        # and a run on another host at the same time counts on its own
        write_run(self.root, 'Other', 'tla', 0, 1000, {'return_mean': '1'}, [('2026-01-01T00:00:00Z', 3600, 0)],
                  host='node2')
        text = '\n'.join(report.cost_section(report.collect(self.root)))
        self.assertIn('| Env | 2 | 2.0 | 1.5 |', text)
        self.assertIn('| Other | 1 | 1.0 | 1.0 |', text)
        self.assertIn('| all | 3 | 3.0 | 2.5 |', text)
        self.assertEqual(report.union_seconds([(0, 10), (5, 20), (30, 40), (32, 35)]), 30)
        self.assertEqual(report.union_seconds([]), 0)


if __name__ == '__main__':
    unittest.main()
