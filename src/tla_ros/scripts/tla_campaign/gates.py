"""A finished TLA run's gate read through the node graph, in one command: its weights evaluated by
evaluate.launch (record:=true) with the learned gate, then with the gate held shut (the slow layer
alone) and held open (the fast layer alone); each evaluation's figures set beside tla_train's
table of the same evaluation (final_evaluation.txt, evaluation_gate_closed.txt and _open.txt: the
graph computes the same episodes, so the figures are the same), and the gate's Q-values beside the
returns that followed them (gate_values, on each evaluation's bag). What the readings of
results/<env>/READING.md quote as the gate's values."""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import time

from . import launch as roslaunch
from . import layers as layer_tables
from . import run_dir as rd

PROG = 'campaign gates'
GATES = ('learned', 'closed', 'open')  # the order of the readings: the run's own, then each layer alone
SUMMARY = 'gates.txt'
SCRIPTS = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
GATE_VALUES = os.path.join(SCRIPTS, 'gate_values')
# A graph evaluation is ten episodes of an env at the graph's pace (minutes for a locomotion task);
# one that takes longer has hung.
EVALUATION_SECONDS = 1800


class GatesError(Exception):
    pass


def table_of(gate):
    """The table an evaluation of that gate writes into its run directory."""
    return 'evaluation.txt' if gate == 'learned' else layer_tables.gate_file(gate)


def tla_train_table(run_dir, weights, gate):
    """tla_train's table of the same evaluation: the run's own (its final weights), or the one
    `tla_train --eval-only --weights` wrote beside a checkpoint's weights; None if there is none."""
    final = os.path.realpath(weights) == os.path.realpath(os.path.join(run_dir, 'weights'))
    if final:
        path = os.path.join(run_dir, 'final_evaluation.txt' if gate == 'learned' else layer_tables.gate_file(gate))
    else:
        path = os.path.join(weights, table_of(gate))
    return path if os.path.exists(path) else None


def evaluate(run_dir, weights, gate, directory, episodes, timeout):
    """evaluate.launch on the weights with this gate, its run directory `directory` (a copy of the
    run's config.yaml, the table, evaluation.bag and roslaunch.log): the graph's table's figures."""
    shutil.rmtree(directory, ignore_errors=True)
    os.makedirs(directory)
    shutil.copy(os.path.join(run_dir, 'config.yaml'), directory)
    log_path = os.path.join(directory, 'roslaunch.log')
    with open(log_path, 'w') as log:
        launch = roslaunch.start('tla_ros', 'evaluate.launch', [
            'run:=' + directory, 'weights:=' + weights, 'record:=true', 'eval_gate:=' + gate,
            'episodes:=%d' % episodes], log)
    try:
        launch.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        raise GatesError('gate %s: the graph\'s evaluation took more than %g s; stopped (see %s)'
                         % (gate, timeout, log_path))
    finally:
        roslaunch.stop(launch)  # (one that has ended is left as it is)
    table = os.path.join(directory, table_of(gate))
    if not os.path.exists(table) or not os.path.exists(os.path.join(directory, 'evaluation.bag')):
        raise GatesError('gate %s: the graph wrote no %s and evaluation.bag (roslaunch exit %d; see %s)'
                         % (gate, table_of(gate), launch.returncode, log_path))
    return layer_tables.read_table(table)


def gate_values(directory, max_action):
    """gate_values on the evaluation's bag (its printout to gate_values.txt, a row per window to
    windows.csv): (percent of windows opened, mean Q(chosen), mean realized, mean Q(open) - Q(keep),
    windows) over its windows."""
    bag, windows = os.path.join(directory, 'evaluation.bag'), os.path.join(directory, 'windows.csv')
    command = [sys.executable, GATE_VALUES, directory, '--bag', bag, '--csv', windows]
    if max_action is not None:
        command += ['--max-action', repr(max_action)]
    done = subprocess.run(command, capture_output=True, text=True)
    with open(os.path.join(directory, 'gate_values.txt'), 'w') as f:
        f.write(done.stdout + done.stderr)
    if done.returncode != 0:
        raise GatesError('gate_values %s failed (exit %d): %s' % (directory, done.returncode, done.stderr.strip()))
    with open(windows, newline='') as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise GatesError('%s: gate_values found no window' % windows)

    def mean(values):
        values = list(values)
        return sum(values) / len(values)

    def chosen(row):
        return float(row['q_open'] if row['open'] == '1' else row['q_keep'])

    return (100.0 * mean(row['open'] == '1' for row in rows), mean(chosen(row) for row in rows),
            mean(float(row['realized']) for row in rows),
            mean(float(row['q_open']) - float(row['q_keep']) for row in rows), len(rows))


# The figures of an evaluation, each printed by tla_core's format_table, so equal evaluations print
# equal numbers. Not the AUC: it is the area under the training run's curve, which a run's tables
# have and an evaluation of its weights alone does not (nan).
COMPARED = [column for column in layer_tables.COLUMNS if column != 'auc']


def differing(graph, trainer):
    """The figures in which two evaluation tables differ."""
    return [column for column in COMPARED if graph[column] != trainer[column]]


HEADER = '%-8s %8s %20s %20s %6s %7s %10s %10s %6s %10s' % (
    'gate', 'episodes', 'graph return', 'tla_train return', 'open%', 'windows', 'Q(chosen)', 'realized', 'ratio',
    'Qopen-keep')


def read_run(run_dir, weights, out, episodes, timeout, max_action):
    """The three evaluations of one run: the summary's lines (also written to <out>/gates.txt)."""
    config = rd.read_config(run_dir)
    if config.get('algo') not in ('tla', 'tla_tabular'):
        raise GatesError('%s: algo is %r; gates reads a TLA run (algo tla or tla_tabular)' % (run_dir, config.get('algo')))
    if float(config.get('consistency_penalty') or 0) != 0 and max_action is None:
        raise GatesError('%s: consistency_penalty is %s, which gate_values charges per unit of |a - a_slow| / '
                         'max_action: give --max-action (the env\'s action bound, e.g. 2 for Pendulum-v1)'
                         % (run_dir, config['consistency_penalty']))
    if episodes is None:
        episodes = int(config.get('eval_episodes', 10))
    lines = ['%s, weights %s, %d episodes through the node graph' % (layer_tables.run_name(run_dir), weights, episodes),
             HEADER]
    for gate in GATES:
        directory = os.path.join(out, gate)
        graph = evaluate(run_dir, weights, gate, directory, episodes, timeout)
        opened, q_chosen, realized, q_gap, windows = gate_values(directory, max_action)
        trainer_path = tla_train_table(run_dir, weights, gate)
        trainer = layer_tables.read_table(trainer_path) if trainer_path else None
        if trainer is None:
            compared = 'none'
        elif trainer['episodes'] != graph['episodes']:
            compared = '%.2f (%d episodes)' % (trainer['return'], trainer['episodes'])
        else:
            compared = '%.2f %s' % (trainer['return'], 'DIFFERS' if differing(graph, trainer) else 'same')
        lines.append('%-8s %8d %20s %20s %6.1f %7d %10.2f %10.2f %6.3f %10.2f' % (
            gate, graph['episodes'], '%.2f ± %.2f' % (graph['return'], graph['std']), compared, opened, windows,
            q_chosen, realized, q_chosen / realized if realized else float('nan'), q_gap))
        if trainer is not None and trainer['episodes'] == graph['episodes'] and differing(graph, trainer):
            lines.append('  gate %s: the graph\'s %s and tla_train\'s %s differ in %s' % (
                gate, os.path.join(directory, table_of(gate)), trainer_path, ', '.join(
                    '%s (%g against %g)' % (c, graph[c], trainer[c]) for c in differing(graph, trainer))))
    with open(os.path.join(out, SUMMARY), 'w') as f:
        f.write('\n'.join(lines) + '\n')
    return lines


def read_locked(run_dir, args):
    """One RUN_DIR, under the run's lock (a campaign that holds it is still making the run)."""
    if not os.path.isdir(run_dir):
        raise GatesError('%s: no such run directory' % run_dir)
    weights = os.path.abspath(args.weights or os.path.join(run_dir, 'weights'))
    if not args.weights and not rd.finished(run_dir):
        raise GatesError('%s: not a finished run (no final_evaluation.txt); give --weights <run dir>/checkpoints/'
                         'step_N for a checkpoint' % run_dir)
    missing = [name for name in ('slow.bin', 'fast.bin', 'gate.bin') if not os.path.exists(os.path.join(weights, name))]
    if missing:
        raise GatesError('%s: no %s (expected the weights slow.bin, fast.bin and gate.bin)' % (weights, ', '.join(missing)))
    lock = rd.take_lock(run_dir)
    if lock is None:
        raise GatesError('%s: a campaign holds this run; skipped' % run_dir)
    try:
        out = os.path.abspath(args.out or os.path.join(run_dir, 'gates', os.path.basename(weights.rstrip(os.sep))))
        if len(args.run_dirs) > 1 and args.out:
            out = os.path.join(out, layer_tables.run_name(run_dir))
        os.makedirs(out, exist_ok=True)
        return read_run(os.path.abspath(run_dir), weights, out, args.episodes, args.timeout,
                        args.max_action), out
    finally:
        os.close(lock)


def main(argv):
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split('\n\n')[0],
                                     epilog='columns: the graph\'s return, tla_train\'s (and whether every figure of '
                                            'the two tables is the same), the share of windows opened, the mean '
                                            'over the windows of Q(chosen) and of the realized sum that followed '
                                            '(gate_values), their ratio, and the mean Q(open) - Q(keep). Exit '
                                            'status: 0 ok, 1 a run that could not be read or whose figures differ, '
                                            '2 a command-line error.')
    parser.add_argument('run_dirs', nargs='+', metavar='RUN_DIR', help='finished TLA run directories')
    parser.add_argument('--weights', metavar='DIR',
                        help='evaluate these weights (a checkpoint: <run dir>/checkpoints/step_N) instead of the final '
                             'ones; tla_train\'s tables are those `tla_train --eval-only --weights` wrote beside them')
    parser.add_argument('--out', metavar='DIR',
                        help='where each evaluation\'s directory goes (default: <run dir>/gates/<weights dir name>; '
                             'with several runs, <out>/<env>/<algo>/seed<N>)')
    parser.add_argument('--episodes', type=int, help='evaluation episodes (default: the run\'s eval_episodes, as '
                                                     'tla_train\'s tables)')
    parser.add_argument('--max-action', type=float, metavar='A',
                        help='the env\'s action bound, for a run with a consistency penalty (gate_values charges it '
                             'per unit of |a - a_slow| / max_action)')
    parser.add_argument('--timeout', type=float, default=EVALUATION_SECONDS,
                        help='seconds for each evaluation (default %(default)s)')
    args = parser.parse_args(argv)
    if args.episodes is not None and args.episodes < 1:
        parser.error('--episodes: expected a number >= 1, got %d' % args.episodes)
    if args.max_action is not None and not args.max_action > 0:
        parser.error('--max-action: expected a number > 0, got %g' % args.max_action)
    if not args.timeout > 0:
        parser.error('--timeout: expected seconds > 0, got %g' % args.timeout)
    if args.weights and len(args.run_dirs) > 1:
        parser.error('--weights: the weights of one run; give one RUN_DIR with it')
    if shutil.which('roslaunch') is None:
        print('%s: roslaunch not found (source devel/setup.bash)' % PROG, file=sys.stderr)
        return 2
    failed = 0
    for run_dir in args.run_dirs:
        started = time.time()
        try:
            lines, out = read_locked(run_dir, args)
            print('\n'.join(lines), flush=True)
            print('%s: wrote %s (%.0f s); beside it a directory per gate: its table, evaluation.bag, gate_values.txt, '
                  'windows.csv and roslaunch.log' % (PROG, os.path.join(out, SUMMARY), time.time() - started), flush=True)
            failed += any('DIFFERS' in line for line in lines)
        except (GatesError, layer_tables.LayersError, OSError, ValueError) as e:
            print('%s: %s' % (PROG, e), file=sys.stderr, flush=True)
            failed += 1
    return 1 if failed else 0
