"""docs/results.md from results/ alone: per env and algorithm, the seeds done and mean ± std over
seeds of the final evaluation's metrics beside the paper's (src/tla_ros/campaigns/
paper_results.yaml), the cells more than one of the paper's std away, the reading of each env
(results/<env>/READING.md, written by hand), learning curves per env, and what the runs cost
(machine-hours, machines, commits, from each run's campaign_history.csv). The same results give
the same file."""
import csv
import math
import os
import subprocess
import sys

import yaml

from . import run_dir as rd

HERE = os.path.dirname(os.path.realpath(__file__))
PAPER = os.path.normpath(os.path.join(HERE, '..', '..', 'campaigns', 'paper_results.yaml'))
PLOT_RUN = os.path.normpath(os.path.join(HERE, '..', 'plot_run'))
ALGOS = ['tla', 'td3', 'td3_ea', 'temporl', 'q', 'q_ea', 'tla_tabular']
# The paper's order: its tables' tasks, then the decision-bounded ones, then the gridworlds.
ENV_ORDER = ['Pendulum-v1', 'MountainCarContinuous-v0-unbounded', 'InvertedPendulum-v2', 'InvertedDoublePendulum-v2',
             'Hopper-v2', 'Walker2d-v2', 'Ant-v2', 'HalfCheetah-v2', 'MountainCarContinuous-v0-D200',
             'LunarLanderContinuous-v2-D70']
READING = 'READING.md'
# (name in paper_results.yaml, heading, progress.csv column, format, scale)
METRICS = [('return', 'return', 'return_mean', '%.2f', 1.0), ('decisions', 'decisions', 'decisions', '%.1f', 1.0),
           ('repetition', 'repetition %', 'action_repetition', '%.1f', 1.0), ('jerk', 'jerk', 'jerk', '%.3f', 1.0),
           ('mmacs', 'MMACs', 'macs', '%.2f', 1e-6), ('auc', 'AUC', 'auc', '%.3f', 1.0)]


def final_row(run_dir):
    with open(os.path.join(run_dir, 'progress.csv')) as f:
        rows = list(csv.DictReader(f))
    return rows[-1] if rows else None


def mean_std(values):
    mean = sum(values) / len(values)
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / len(values))


def cell_text(values, fmt):
    if not values:
        return '-'
    mean, std = mean_std(values)
    return (fmt % mean) + ' ± ' + (fmt % std) if len(values) > 1 else fmt % mean


def seeds_text(count):
    return '%d seed%s' % (count, '' if count == 1 else 's')


def seed_number(name):
    return int(name[4:]) if name.startswith('seed') and name[4:].isdigit() else None


class RunResult:
    def __init__(self, seed, row, run_dir):
        self.seed, self.row, self.run_dir = seed, row, run_dir
        self.history = rd.read_history(run_dir)

    def value(self, column, scale):
        text = self.row.get(column)
        return None if text in (None, '', 'nan') else float(text) * scale

    def seconds(self):
        return sum(float(h['seconds']) for h in self.history)

    def history_complete(self):
        """Whether the history has every process of the run (the first started at step 0)."""
        return bool(self.history) and int(self.history[0]['from_step']) == 0


def collect(results_dir):
    """{env: {algo: [RunResult]}} of the finished runs."""
    found = {}
    for env in sorted(os.listdir(results_dir)):
        if not os.path.isdir(os.path.join(results_dir, env)):
            continue
        for algo in sorted(os.listdir(os.path.join(results_dir, env))):
            algo_dir = os.path.join(results_dir, env, algo)
            if not os.path.isdir(algo_dir):
                continue
            seeds = sorted((s for s in os.listdir(algo_dir) if seed_number(s) is not None), key=seed_number)
            for seed_dir in seeds:
                run_dir = os.path.join(algo_dir, seed_dir)
                if not rd.finished(run_dir):
                    continue
                row = final_row(run_dir)
                if row:
                    found.setdefault(env, {}).setdefault(algo, []).append(RunResult(seed_number(seed_dir), row, run_dir))
    return found


def env_key(env):
    return (ENV_ORDER.index(env), env) if env in ENV_ORDER else (len(ENV_ORDER), env)


def algo_key(algo):
    return (ALGOS.index(algo), algo) if algo in ALGOS else (len(ALGOS), algo)


def env_section(env, algos, paper, results_dir, plots_dir, out_dir):
    headings = ['algo', 'seeds']
    for _, heading, _, _, _ in METRICS:
        headings += [heading, 'paper'] + (['Δσ'] if heading == 'return' else [])
    lines = ['## ' + env, '', '| ' + ' | '.join(headings) + ' |', '|' + '---|' * len(headings)]
    outside = []
    for algo in sorted(algos, key=algo_key):
        runs = algos[algo]
        ref = paper.get(algo, {})
        row = ['`%s`' % algo, ' '.join(str(r.seed) for r in runs)]
        for name, heading, column, fmt, scale in METRICS:
            values = [v for v in (r.value(column, scale) for r in runs) if v is not None]
            row += [cell_text(values, fmt), fmt % ref[name] if name in ref else '-']
            if name == 'return':
                if values and 'return' in ref and ref.get('return_std', 0) > 0:
                    distance = (mean_std(values)[0] - ref['return']) / ref['return_std']
                    row.append('%+.1f' % distance)
                    if abs(distance) > 1.0:
                        outside.append('`%s` return %s against %s (%+.1f of the paper\'s std, %s)' % (
                            algo, fmt % mean_std(values)[0], fmt % ref['return'], distance, seeds_text(len(values))))
                elif values and 'return' in ref and ref.get('return_std') == 0 and mean_std(values)[0] != ref['return']:
                    row.append('≠')  # the paper's std is 0: any difference is outside it
                    outside.append('`%s` return %s against %s (the paper\'s std is 0)' % (
                        algo, fmt % mean_std(values)[0], fmt % ref['return']))
                else:
                    row.append('-')
        lines.append('| ' + ' | '.join(row) + ' |')
    if outside:
        lines += ['', 'More than one of the paper\'s std from its mean: ' + '; '.join(outside) + '.']
    spot_check = os.path.join(results_dir, env, 'spot_check.txt')
    if os.path.exists(spot_check):
        with open(spot_check) as f:
            lines += ['', 'Graph spot-check (`campaign spot-check`): ' + f.read().strip()]
    reading = os.path.join(results_dir, env, READING)
    if os.path.exists(reading):
        with open(reading) as f:
            lines += ['', f.read().strip()]
    if plots_dir:
        figure = os.path.join(plots_dir, env + '.png')
        run_dirs = [r.run_dir for algo in sorted(algos, key=algo_key) for r in algos[algo]]
        done = subprocess.run([sys.executable, PLOT_RUN] + run_dirs + ['--compare', figure],
                              capture_output=True, text=True)
        if done.returncode == 0:
            lines += ['', '![%s learning curves](%s)' % (env, os.path.relpath(figure, out_dir))]
        else:
            print('campaign report: %s: no figure: %s' % (env, done.stderr.strip()), file=sys.stderr)
    return lines + ['']


def cost_section(found):
    """Machine-hours per env, and the machines and commits the runs were made on."""
    lines = ['## What the runs cost', '',
             'Wall-clock hours of the processes that made the runs (each run\'s campaign_history.csv), '
             'one or two runs at a time on each machine.', '',
             '| env | runs | hours |', '|---|---|---|']
    machines, total, unknown = {}, 0.0, 0
    for env in sorted(found, key=env_key):
        runs = [r for algo in found[env].values() for r in algo]
        hours = sum(r.seconds() for r in runs) / 3600.0
        unknown += sum(1 for r in runs if not r.history_complete())
        total += hours
        lines.append('| %s | %d | %.1f |' % (env, len(runs), hours))
        for r in runs:
            for h in r.history:
                key = (h['cpu'], h['isa'], h['openblas_coretype'] or 'unset')
                machines.setdefault(key, set()).add(h['commit'])
    lines.append('| all | %d | %.1f |' % (sum(len(a) for e in found.values() for a in e.values()), total))
    if unknown:
        lines += ['', '%d runs have processes missing from their history (made before the campaign kept one, or killed '
                          'before it kept their rows up to date): their hours are not all counted.' % unknown]
    if machines:
        lines += ['', 'Machines (CPU, vector ISA, OPENBLAS_CORETYPE) and the commits run on them:', '']
        for (cpu, isa, coretype), commits in sorted(machines.items()):
            lines.append('- %s, %s, %s: %s' % (cpu, isa, coretype, ', '.join(sorted(commits))))
    return lines + ['']


def report(found, results_dir, plots_dir, out_dir):
    with open(PAPER) as f:
        paper_results = yaml.safe_load(f)
    lines = ['# Results: the paper\'s tables, reproduced', '',
             'Generated by `rosrun tla_ros campaign report` from `results/` alone: do not edit by hand (an '
             'env\'s reading is `results/<env>/READING.md`). Each run is `tla_train` on the env\'s config, run by '
             '`rosrun tla_ros campaign <spec>` (the specs: `src/tla_ros/campaigns/tier*.yaml`); its result is its '
             'final evaluation, the last row of its progress.csv. Mean ± std over the seeds done; "paper" is '
             'the paper\'s mean over 10 seeds (`src/tla_ros/campaigns/paper_results.yaml`); Δσ is (ours − '
             'paper) / the paper\'s std, which the paper gives for the return only. MMACs are million '
             'multiply-accumulates per episode; AUC is the normalised area under the evaluation curve.', '']
    for env in sorted(found, key=env_key):
        lines += env_section(env, found[env], paper_results.get(env, {}), results_dir, plots_dir, out_dir)
    lines += cost_section(found)
    return '\n'.join(lines)


def main(argv, workspace):
    import argparse
    parser = argparse.ArgumentParser(prog='campaign report', description=__doc__.split('\n\n')[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--results-dir', default=os.path.join(workspace, 'results'))
    parser.add_argument('--out', default=os.path.join(workspace, 'docs', 'results.md'))
    parser.add_argument('--plots', default=os.path.join(workspace, 'docs', 'plots', 'results'),
                        help='directory for the learning-curve figures ("" for none)')
    args = parser.parse_args(argv)
    found = collect(args.results_dir) if os.path.isdir(args.results_dir) else {}
    if not found:
        print('campaign report: no finished run in %s' % args.results_dir, file=sys.stderr)
        return 1
    if args.plots:
        os.makedirs(args.plots, exist_ok=True)
    text = report(found, args.results_dir, args.plots, os.path.dirname(os.path.abspath(args.out)))
    with open(args.out, 'w') as f:
        f.write(text)
    print('campaign report: %d envs, %d runs -> %s' % (
        len(found), sum(len(r) for a in found.values() for r in a.values()), args.out))
    return 0
