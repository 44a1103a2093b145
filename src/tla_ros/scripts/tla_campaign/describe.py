"""What one run did, from its directory alone (a run directory, finished or still going, or its
results): its final evaluation, its learning curve at a few steps, its best evaluation, the first
step its evaluations pass given returns, how many evaluations had an episode that ended early
(the env terminated it before its time limit), its training episodes between the curve's steps
(their length, return per step and, for TLA, the fast layer's share of the steps), and the
processes that ran it. The figures a reading of the run quotes, counted over every evaluation and
episode rather than read off a plot."""
import csv
import math
import os

import yaml

from . import run_dir as rd

PROG = 'campaign describe'


class RunDescriptionError(Exception):
    pass


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


class Evaluation:
    """One evaluation: progress.csv's row and its episodes of episodes.csv."""

    def __init__(self, row, episodes):
        self.step = int(row['total_steps'])
        self.return_mean, self.return_std = float(row['return_mean']), float(row['return_std'])
        self.length = float(row['length'])
        self.decisions, self.fast_steps = float(row['decisions']), float(row['fast_steps'])
        self.episodes = episodes

    def ended_early(self):
        """Episodes the env terminated (not cut at its time limit)."""
        return sum(1 for e in self.episodes if e['terminal'] == '1')


def load(run_dir):
    """(config, [Evaluation] in step order, training episodes in step order); raises
    RunDescriptionError naming a missing file."""
    paths = {name: os.path.join(run_dir, name) for name in ('config.yaml', 'progress.csv', 'episodes.csv')}
    for name, path in paths.items():
        if not os.path.exists(path):
            raise RunDescriptionError('%s: no %s (expected a run directory or its results)' % (run_dir, name))
    with open(paths['config.yaml']) as f:
        config = yaml.safe_load(f) or {}
    by_step, training = {}, []
    for episode in read_csv(paths['episodes.csv']):
        if episode['evaluation'] == '1':
            by_step.setdefault(int(episode['total_steps']), []).append(episode)
        else:
            training.append(episode)
    evaluations = []
    for row in read_csv(paths['progress.csv']):  # one row per evaluation, one evaluation per step
        evaluations.append(Evaluation(row, by_step.get(int(row['total_steps']), [])))
    return config, evaluations, training


def training_line(start, end, episodes, gated):
    """The training episodes that ended in (start, end]: how long, how much a step and, for a gated
    algorithm, how often its fast layer acted."""
    span = '  %d-%d: ' % (start, end)
    if not episodes:
        return span + 'no episode ended'
    steps = sum(int(e['length']) for e in episodes)
    line = span + '%d episodes, %.1f steps each, %.2f return a step' % (
        len(episodes), steps / len(episodes), sum(float(e['return']) for e in episodes) / max(1, steps))
    if gated:
        fast = sum(int(e['fast_steps']) for e in episodes)
        line += ', fast layer on %.1f %% of steps' % (100.0 * fast / max(1, steps))
    return line


def describe(run_dir, every=None, passes=(), early_from=0):
    """The description's lines."""
    config, evaluations, training = load(run_dir)
    if not evaluations:
        raise RunDescriptionError('%s: progress.csv has no evaluation yet' % run_dir)
    steps = int(config.get('steps', evaluations[-1].step))
    if every is None:  # about ten points, each on an evaluation
        spacing = max(0, int(config.get('eval_frequency', 0))) or max(1, steps // 10)
        every = spacing * max(1, round(steps / 10 / spacing))
    last = evaluations[-1]
    lines = ['%s: %s %s seed %s, %d steps, %s' % (
        run_dir, config.get('env', '?'), config.get('algo', '?'), config.get('seed', '?'), steps,
        'finished' if rd.finished(run_dir) else 'at step %d' % last.step)]
    lines.append('%s evaluation (step %d): %.2f ± %.2f, %.1f steps and %.1f decisions (%.1f fast steps) per '
                 'episode, %d of %d episodes ended early' % (
                     'final' if rd.finished(run_dir) else 'last', last.step, last.return_mean, last.return_std,
                     last.length, last.decisions, last.fast_steps, last.ended_early(), len(last.episodes)))
    curve = [e for e in evaluations if e.step % every == 0]
    lines.append('curve: ' + ', '.join('%d: %.2f' % (e.step, e.return_mean) for e in curve))
    best = max(evaluations, key=lambda e: e.return_mean)
    lines.append('best evaluation: %.2f ± %.2f at step %d' % (best.return_mean, best.return_std, best.step))
    for threshold in passes:
        first = next((e for e in evaluations if e.return_mean > threshold), None)
        lines.append('first passes %g: %s' % (threshold, 'at step %d' % first.step if first else 'never'))
    later = [e for e in evaluations if e.step >= early_from]
    early = [e for e in later if e.ended_early()]
    lines.append('evaluations from step %d with an episode that ended early: %d of %d%s' % (
        early_from, len(early), len(later),
        (' (%.1f-%.1f steps per episode, std up to %.2f)' % (min(e.length for e in early), max(e.length for e in early),
                                                           max(e.return_std for e in early))) if early else ''))
    lines.append('training episodes between the curve\'s steps:')
    bounds = [e.step for e in curve] + ([last.step] if curve[-1].step != last.step else [])
    for start, end in zip(bounds, bounds[1:]):
        lines.append(training_line(start, end, [e for e in training if start < int(e['total_steps']) <= end],
                                   config.get('algo') == 'tla'))
    history = rd.read_history(run_dir)
    seconds = sum(float(h['seconds']) for h in history)
    lines.append('processes: %d, %.2f h in all' % (len(history), seconds / 3600.0))
    lines += ['  from step %s: %.2f h, exit %s, commit %s, %s %s' % (
        h['from_step'], float(h['seconds']) / 3600.0, h['exit_status'], h['commit'], h['cpu'], h['isa'])
        for h in history]
    return lines


def main(argv):
    import argparse
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split('\n\n')[0])
    parser.add_argument('run_dirs', nargs='+', metavar='RUN_DIR',
                        help='a run directory (e.g. ~/.ros/tla_campaigns/tier2/Hopper-v2/tla/seed1) or its results '
                             '(results/Hopper-v2/tla/seed1)')
    parser.add_argument('--every', type=int, help='the curve\'s steps: every this many (default: the multiple of '
                        'the evaluation interval nearest a tenth of the run)')
    parser.add_argument('--passes', type=float, nargs='+', default=[], metavar='RETURN',
                        help='for each, the first step whose evaluation\'s mean return is above it')
    parser.add_argument('--early-from', type=int, default=0, metavar='STEP',
                        help='count the evaluations with an episode that ended early from this step on (default 0)')
    args = parser.parse_args(argv)
    if args.every is not None and args.every < 1:
        parser.error('--every: expected >= 1, got %d' % args.every)
    if any(math.isnan(p) for p in args.passes):
        parser.error('--passes: expected numbers, got nan')
    status = 0
    for run_dir in args.run_dirs:
        try:
            print('\n'.join(describe(run_dir, args.every, args.passes, args.early_from)))
        except BrokenPipeError:
            raise  # the reader went away: not the run's fault (the campaign script ends quietly)
        except (RunDescriptionError, OSError, ValueError, KeyError, yaml.YAMLError) as e:
            print('%s: %s' % (PROG, e), flush=True)
            status = 1
    return status
