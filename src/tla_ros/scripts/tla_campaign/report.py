"""docs/results.md from results/ alone: a summary of every env's final return per algorithm, with
the reading across the envs (results/READING.md, written by hand); per env and algorithm, the
seeds done and mean ± std over seeds of the final evaluation's metrics beside the paper's
(src/tla_ros/campaigns/paper_results.yaml), the cells more than one of the paper's std away, the
reading of each env (results/<env>/READING.md, written by hand), learning curves per env, and
what the runs cost (process-hours and machine-hours, machines, commits, from each run's
campaign_history.csv). The same results give the same file."""
import datetime
import math
import os
import re
import subprocess
import sys

import yaml

from . import layers as layer_tables
from . import run_dir as rd

from .paths import PAPER, SCRIPTS

PLOT_RUN = os.path.join(SCRIPTS, 'plot_run')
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


def mean_std(values):
    """Mean and population std (divisor n, as numpy's default)."""
    mean = sum(values) / len(values)
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / len(values))


def number_text(fmt, value):
    """value in fmt, without the sign of a value that rounds to 0 (-0.00)."""
    text = fmt % value
    return fmt % 0.0 if float(text) == 0.0 else text


def cell_text(values, fmt, runs):
    if not values:
        return '-'
    mean, std = mean_std(values)
    text = number_text(fmt, mean) + ' ± ' + (fmt % std) if len(values) > 1 else number_text(fmt, mean)
    # a metric some runs have no value of (nan) is the mean of the others: say how many
    return text if len(values) == runs else '%s (%d of %d seeds)' % (text, len(values), runs)


def decimals(value):
    """The decimals the paper printed a value with (its YAML number as written: 0, 543.6, 0.07)."""
    text = repr(value)
    return len(text.split('.')[1]) if '.' in text and 'e' not in text else 0


# The authors' code starts the previous action at -100, so its jerk per step has an extra
# |a_0 + 100| / L for an episode of L steps (reference-implementation.md); ours has none.
JERK_START = 100.0


def paper_jerk_text(ref, fmt):
    if 'jerk' not in ref:
        return '-'
    if 'length' not in ref:
        return fmt % ref['jerk']
    return '%s (%s)' % (fmt % ref['jerk'], number_text(fmt, ref['jerk'] - JERK_START / ref['length']))


def seeds_text(count):
    return '%d seed%s' % (count, '' if count == 1 else 's')


def seed_number(name):
    return int(name[4:]) if name.startswith('seed') and name[4:].isdigit() else None


class RunResult:
    def __init__(self, seed, row, run_dir):
        self.seed, self.row, self.run_dir = seed, row, run_dir
        self.history = rd.read_history(run_dir)

    def value(self, column, scale):
        try:
            value = float(self.row.get(column))
        except (TypeError, ValueError):
            return None
        return None if math.isnan(value) else value * scale

    def seconds(self):
        return sum(float(h['seconds']) for h in self.history)

    def intervals(self):
        """(host, start, end), the times in seconds since the epoch, of each process the history has."""
        spans = []
        for h in self.history:
            start = datetime.datetime.strptime(h['started_utc'], rd.STARTED_FORMAT)
            start = start.replace(tzinfo=datetime.timezone.utc).timestamp()
            spans.append((h['host'], start, start + float(h['seconds'])))
        return spans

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
                row = rd.final_progress_row(run_dir)
                if row:
                    found.setdefault(env, {}).setdefault(algo, []).append(RunResult(seed_number(seed_dir), row, run_dir))
    return found


def env_key(env):
    return (ENV_ORDER.index(env), env) if env in ENV_ORDER else (len(ENV_ORDER), env)


def algo_key(algo):
    return (ALGOS.index(algo), algo) if algo in ALGOS else (len(ALGOS), algo)


def distance_text(values, ref, algo, fmt, outside):
    """The Δσ cell of a return, noting in `outside` a mean more than one of the paper's std away."""
    if not values or 'return' not in ref or 'return_std' not in ref:
        return '-'
    mean = mean_std(values)[0]
    if ref['return_std'] > 0:
        distance = (mean - ref['return']) / ref['return_std']
        if abs(distance) > 1.0:
            outside.append('`%s` return %s against %s (%+.1f of the paper\'s std, %s)' % (
                algo, fmt % mean, fmt % ref['return'], distance, seeds_text(len(values))))
        return '%+.1f' % distance
    # The paper's std is 0: a difference it would have printed is outside it.
    places = decimals(ref['return'])
    if round(mean, places) == round(ref['return'], places):
        return '='
    outside.append('`%s` return %s against %s (the paper\'s std is 0)' % (algo, fmt % mean, fmt % ref['return']))
    return '≠'


# plot_run's notes that say a figure shows less than the runs (not those about config keys)
FIGURE_CUT = re.compile(r'evaluation steps?|appears more than once')


def env_section(env, algos, paper, results_dir, plots_dir, out_dir):
    headings = ['algo', 'seeds']
    for _, heading, _, _, _ in METRICS:
        headings += [heading, 'paper'] + (['Δσ'] if heading == 'return' else [])
    lines = ['## ' + env, '', '| ' + ' | '.join(headings) + ' |', '|' + '---|' * len(headings)]
    outside, other_budgets = [], set()
    for algo in sorted(algos, key=algo_key):
        runs = algos[algo]
        ref = paper.get(algo, {})
        steps = {rd.config_steps(r.run_dir) for r in runs}
        row = ['`%s`' % algo, ' '.join(str(r.seed) for r in runs)]
        for name, heading, column, fmt, scale in METRICS:
            values = [v for v in (r.value(column, scale) for r in runs) if v is not None]
            if name == 'jerk':
                paper_text = paper_jerk_text(ref, fmt)
            elif name == 'auc' and name in ref and (None in steps or steps != {paper.get('steps')}):
                paper_text = '-'  # an area under a curve compares only at equal budgets
                other_budgets |= steps
            else:
                paper_text = fmt % ref[name] if name in ref else '-'
            row += [cell_text(values, fmt, len(runs)), paper_text]
            if name == 'return':
                row.append(distance_text(values, ref, algo, fmt, outside))
        lines.append('| ' + ' | '.join(row) + ' |')
    if outside:
        lines += ['', 'More than one of the paper\'s std from its mean: ' + '; '.join(outside) + '.']
    if other_budgets:
        budgets = ['{:,}'.format(s) for s in sorted(s for s in other_budgets if s is not None)]
        budgets += ['a number their config does not record'] if None in other_budgets else []
        paper_budget = '{:,}'.format(paper['steps']) if 'steps' in paper else 'a number it does not give of'
        lines += ['', 'AUC: the paper\'s is for %s training steps and these runs train %s, so it is not set beside '
                      'theirs.' % (paper_budget, ', '.join(budgets))]
    lines += layers_table(algos.get('tla', []))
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
            # What the figure leaves out: seeds of different lengths are cut to their shared steps.
            notes = [line.split(': ', 1)[-1] for line in done.stderr.splitlines() if FIGURE_CUT.search(line)]
            if notes:
                lines += ['', 'The figure: ' + '; '.join(notes) + '.']
        else:
            print('campaign report: %s: no figure: %s' % (env, done.stderr.strip()), file=sys.stderr)
    return lines + ['']


def steps_text(steps):
    """A training budget as the tables write it: 30k, 1M, 500k."""
    if steps is None:
        return '?'
    if steps >= 1000000 and steps % 1000000 == 0:
        return '%dM' % (steps // 1000000)
    return '%dk' % (steps // 1000) if steps % 1000 == 0 else str(steps)


def budget_text(runs, paper):
    """The env's training steps, and the paper's where they differ (a Δσ at another budget is no
    like-for-like comparison)."""
    ours = sorted({rd.config_steps(r.run_dir) for algo in runs.values() for r in algo}, key=lambda s: (s is None, s))
    text = ', '.join(steps_text(s) for s in ours)
    if 'steps' in paper and ours != [paper['steps']]:
        text += ' (paper: %s)' % steps_text(paper['steps'])
    return text


def heading_anchor(heading):
    """The anchor GitHub gives a heading: lower case, punctuation but hyphens and underscores
    dropped, spaces to hyphens."""
    return re.sub(r'[^\w\- ]', '', heading.lower()).replace(' ', '-')


def summary_section(found, paper_results, results_dir):
    """One table of every env's final return per algorithm, each env linked to its section, and the
    reading across the envs (results/READING.md, written by hand) when there is one."""
    algos = sorted({algo for env in found.values() for algo in env}, key=algo_key)
    _, _, column, fmt, scale = METRICS[0]
    lines = ['## Summary', '',
             'The final return, mean over the seeds done (their count in parentheses), and where the paper gives '
             'its mean, the difference in units of the paper\'s std (Δσ, or = and ≠ where that std is 0); bold '
             'where ours is more than one of the paper\'s std away; steps is the training budget, with the '
             'paper\'s where it differs (a return after fewer steps than the paper\'s is expected to fall short '
             'of it). Each env\'s section has every metric, the paper\'s values and the reading.', '',
             '| env | steps | ' + ' | '.join('`%s`' % a for a in algos) + ' |', '|---|---|' + '---|' * len(algos)]
    for env in sorted(found, key=env_key):
        paper = paper_results.get(env, {})
        row = ['[%s](#%s)' % (env, heading_anchor(env)), budget_text(found[env], paper)]
        for algo in algos:
            runs = found[env].get(algo, [])
            values = [v for v in (r.value(column, scale) for r in runs) if v is not None]
            if not values:
                row.append('-')
                continue
            outside = []
            distance = distance_text(values, paper.get(algo, {}), algo, fmt, outside)
            against_paper = {'-': [], '=': ['='], '≠': ['≠']}.get(distance, [distance + 'σ'])
            seeds = seeds_text(len(runs)) if len(values) == len(runs) else '%d of %d seeds' % (len(values), len(runs))
            cell = '%s (%s)' % (number_text(fmt, mean_std(values)[0]), ', '.join(against_paper + [seeds]))
            row.append('**%s**' % cell if outside else cell)
        lines.append('| ' + ' | '.join(row) + ' |')
    reading = os.path.join(results_dir, READING)
    if os.path.exists(reading):
        with open(reading) as f:
            lines += ['', f.read().strip()]
    return lines + ['']


def layers_table(runs):
    """Each layer of the TLA seeds alone (`campaign layers`' tables in their results) beside the
    learned gate: return ± std and episode length. A table that cannot be read is named on stderr
    and its seed left out."""
    rows = []
    for r in runs:
        paths = [os.path.join(r.run_dir, table) for table in layer_tables.TABLES]
        if not all(os.path.exists(path) for path in paths):
            continue
        try:
            tables = [layer_tables.read_table(path) for path in paths]
        except (layer_tables.LayersError, OSError) as e:
            print('campaign report: %s: left out of the layers table: %s' % (r.run_dir, e), file=sys.stderr)
            continue
        learned = {'return': r.value('return_mean', 1.0), 'std': r.value('return_std', 1.0),
                   'length': r.value('length', 1.0)}
        cells = [('%.2f ± %.2f (%.1f steps)' % (t['return'], t['std'], t['length'])
                  if None not in (t['return'], t['std'], t['length']) else '-') for t in [learned] + tables]
        rows.append('| %d | %s |' % (r.seed, ' | '.join(cells)))
    if not rows:
        return []
    return ['', 'Each layer of TLA alone, from the final weights (`campaign layers`): the gate held open at every '
                'window (the fast layer acts at every step) or held shut (the slow layer alone), beside the '
                'learned gate; return ± std over the evaluation episodes, and their mean length.', '',
            '| `tla` seed | learned gate | fast layer alone | slow layer alone |', '|---|---|---|---|'] + rows


def union_seconds(intervals):
    """The time covered by at least one of these (start, end) intervals."""
    covered, end = 0.0, None
    for start, stop in sorted(intervals):
        if end is None or start > end:
            covered += stop - start
            end = stop
        elif stop > end:
            covered += stop - end
            end = stop
    return covered


def machine_seconds(spans):
    """Per host, the time at least one process ran on it; summed over the hosts."""
    hosts = {}
    for host, start, end in spans:
        hosts.setdefault(host, []).append((start, end))
    return sum(union_seconds(intervals) for intervals in hosts.values())


def cost_section(found):
    """Process-hours and machine-hours per env, and the machines and commits the runs were made on."""
    lines = ['## What the runs cost', '',
             'From each run\'s campaign_history.csv. Process-hours add up the wall-clock time of every process '
             'that made the runs (a two-thread run counts once); machine-hours are the time at least one of them '
             'was running on a host, so runs side by side on one host count once.', '',
             '| env | runs | process-hours | machine-hours |', '|---|---|---|---|']
    machines, total, unknown, spans = {}, 0.0, 0, []
    for env in sorted(found, key=env_key):
        runs = [r for algo in found[env].values() for r in algo]
        hours = sum(r.seconds() for r in runs) / 3600.0
        env_spans = [span for r in runs for span in r.intervals()]
        spans += env_spans
        unknown += sum(1 for r in runs if not r.history_complete())
        total += hours
        lines.append('| %s | %d | %.1f | %.1f |' % (env, len(runs), hours, machine_seconds(env_spans) / 3600.0))
        for r in runs:
            for h in r.history:
                key = (h['cpu'], h['isa'], h['openblas_coretype'] or 'unset')
                machines.setdefault(key, set()).add(h['commit'])
    lines.append('| all | %d | %.1f | %.1f |' % (sum(len(a) for e in found.values() for a in e.values()), total,
                                                machine_seconds(spans) / 3600.0))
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
             '`rosrun tla_ros campaign <spec>` (the specs: `src/tla_ros/campaigns/*.yaml`, the tiers and the '
             'labelled experiments); its result is its final evaluation, the last row of its progress.csv. '
             'Mean ± std over the seeds done; "paper" is '
             'the paper\'s mean over 10 seeds (`src/tla_ros/campaigns/paper_results.yaml`). Our std is the population '
             'std over seeds (divisor n). Δσ is (ours − paper) / the paper\'s std, which the paper gives for the '
             'return only; where that std is 0, = or ≠ says whether our mean rounds to the paper\'s at the '
             'decimals it printed. MMACs are million multiply-accumulates per episode.', '',
             'Jerk: the authors\' code starts each episode\'s previous action at −100, which adds about 100/L to '
             'the jerk per step of an L-step episode; ours has no such term. Where the paper\'s table gives L (an '
             'env of fixed length, an InvertedPendulum return of 1000, or TD3\'s decisions, one a step: a mean '
             'length), the paper\'s value less 100/L follows it in parentheses.', '',
             'AUC is the area under the evaluation curve (trapezoids over every evaluation, from the untrained '
             'one at step 0), normalised by the env config\'s return range (`return_min`, `return_max`); `-` '
             'where the config has none. The paper does not give the range it normalised by, and its value is '
             'left out where its training budget is not the runs\'.', '']
    lines += summary_section(found, paper_results, results_dir)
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
