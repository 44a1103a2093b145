"""A finished TLA run's gate read through the node graph, in one command: its weights evaluated by
evaluate.launch (record:=true) with the learned gate, then with the gate held shut (the slow layer
alone) and held open (the fast layer alone); each evaluation's figures set beside tla_train's
table of the same evaluation (final_evaluation.txt, evaluation_gate_closed.txt and _open.txt: the
graph computes the same episodes, so the figures are the same), and the gate's Q-values beside the
returns that followed them (gate_values, on each evaluation's bag). What the readings of
results/<env>/READING.md quote as the gate's values."""
import argparse
import csv
import importlib.machinery
import importlib.util
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

from . import launch as roslaunch
from . import layers as layer_tables
from . import run_dir as rd
from .paths import SCRIPTS

PROG = 'campaign gates'
GATES = ('learned', 'closed', 'open')  # the order of the readings: the run's own, then each layer alone
SUMMARY = 'gates.txt'
# In each gate's directory: it was made by this command, which may replace it (and nothing else).
MARKER = '.campaign_gates'
GATE_VALUES = os.path.join(SCRIPTS, 'gate_values')
# The figures of an evaluation, each printed by tla_core's format_table, so equal evaluations print
# equal numbers. Not the AUC: it is the area under the training run's curve, which a run's tables
# have and an evaluation of its weights alone does not (nan).
COMPARED = [column for column in layer_tables.COLUMNS if column != 'auc']
HEADER = '%-8s %8s %20s %20s %6s %7s %10s %10s %6s %10s' % (
    'gate', 'episodes', 'graph return', 'tla_train return', 'open%', 'windows', 'Q(chosen)', 'realized', 'ratio',
    'Qopen-keep')


class GatesError(Exception):
    pass


def load_gate_values():
    """The gate_values tool as a module (a script without .py), for its reading of config.yaml."""
    loader = importlib.machinery.SourceFileLoader('gate_values', GATE_VALUES)
    module = importlib.util.module_from_spec(importlib.util.spec_from_loader('gate_values', loader))
    loader.exec_module(module)
    return module


def table_of(gate):
    """The table an evaluation of that gate writes into its run directory."""
    return 'evaluation.txt' if gate == 'learned' else layer_tables.gate_file(gate)


def tla_train_tables(run_dir, weights):
    """{gate: tla_train's table of the same evaluation, or None}: the run's own (its final weights),
    or those `tla_train --eval-only --weights` wrote beside a checkpoint's weights."""
    final = os.path.realpath(weights) == os.path.realpath(os.path.join(run_dir, 'weights'))
    tables = {}
    for gate in GATES:
        if final:
            path = os.path.join(run_dir, 'final_evaluation.txt' if gate == 'learned' else layer_tables.gate_file(gate))
        else:
            path = os.path.join(weights, table_of(gate))
        tables[gate] = (path, layer_tables.read_table(path)) if os.path.exists(path) else None
    return tables


def episodes_of(config, episodes):
    if episodes is not None:
        return episodes
    value = config.get('eval_episodes', 10)
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise GatesError('config.yaml: eval_episodes is %r, expected a whole number >= 1 (or give --episodes)'
                         % (value,))
    return value


def check_out(out, run_dir, weights):
    """Refuses an output directory that would put a gate's directory on the run's own files: each
    gate's directory is replaced when it is made again."""
    real_out = os.path.realpath(out)
    for name, path in (('the run directory', run_dir), ('the weights', weights)):
        real = os.path.realpath(path)
        inside_a_gate = real.startswith(real_out + os.sep) and os.path.relpath(real, real_out).split(os.sep)[0] in GATES
        if real_out == real or inside_a_gate:
            raise GatesError('--out %s: its gate directories (%s) would hold %s (%s); give a directory of its own '
                             '(default: <run dir>/gates/<weights dir name>)' % (out, ', '.join(GATES), name, path))
    for gate in GATES:
        directory = os.path.join(out, gate)
        if os.path.exists(directory) and not os.path.exists(os.path.join(directory, MARKER)):
            raise GatesError('%s is there and was not made by campaign gates (no %s in it): not replaced; move it or '
                             'give another --out' % (directory, MARKER))


def replace_directory(made, directory):
    """Puts the evaluation made in `made` where `directory` was (one this command made before)."""
    if os.path.exists(directory):
        old = directory + '.old'
        shutil.rmtree(old, ignore_errors=True)
        os.rename(directory, old)
        os.rename(made, directory)
        shutil.rmtree(old)
    else:
        os.rename(made, directory)


def evaluate(run_dir, weights, gate, out, episodes, timeout):
    """evaluate.launch on the weights with this gate, in a new directory of out (a copy of the run's
    config.yaml, then the graph's table, evaluation.bag and roslaunch.log): (that directory, the
    table's figures). An evaluation that fails leaves its directory as <gate>.failed."""
    made = tempfile.mkdtemp(prefix='.%s.' % gate, dir=out)
    open(os.path.join(made, MARKER), 'w').close()
    shutil.copy(os.path.join(run_dir, 'config.yaml'), made)
    log_path = os.path.join(made, 'roslaunch.log')
    try:
        with open(log_path, 'w') as log:
            launch = roslaunch.Launch('tla_ros', 'evaluate.launch', [
                'run:=' + made, 'weights:=' + weights, 'record:=true', 'eval_gate:=' + gate,
                'episodes:=%d' % episodes], log)
        try:
            launch.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            raise GatesError('gate %s: the graph\'s evaluation took more than %g s; stopped' % (gate, timeout))
        finally:
            launch.stop()  # (one that has ended leaves nothing to stop)
        if not os.path.exists(os.path.join(made, table_of(gate))) or \
                not os.path.exists(os.path.join(made, 'evaluation.bag')):
            raise GatesError('gate %s: the graph wrote no %s and evaluation.bag (roslaunch exit %d)'
                             % (gate, table_of(gate), launch.returncode))
        return made, layer_tables.read_table(os.path.join(made, table_of(gate)))
    except BaseException as e:
        failed = os.path.join(out, gate + '.failed')
        shutil.rmtree(failed, ignore_errors=True)
        os.rename(made, failed)
        if isinstance(e, GatesError):
            raise GatesError('%s (see %s)' % (e, os.path.join(failed, 'roslaunch.log')))
        raise


def gate_values(directory, max_action, timeout):
    """gate_values on the evaluation's bag (its printout to gate_values.txt, a row per window to
    windows.csv): (percent of windows opened, mean Q(chosen), mean realized, mean Q(open) - Q(keep),
    windows) over its windows."""
    bag, windows = os.path.join(directory, 'evaluation.bag'), os.path.join(directory, 'windows.csv')
    command = [sys.executable, GATE_VALUES, directory, '--bag', bag, '--csv', windows]
    if max_action is not None:
        command += ['--max-action', repr(max_action)]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        raise GatesError('gate_values %s took more than %g s; stopped' % (directory, timeout))
    with open(os.path.join(directory, 'gate_values.txt'), 'w') as f:
        f.write(done.stdout + done.stderr)
    if done.returncode != 0:
        raise GatesError('gate_values %s failed (exit %d): %s' % (directory, done.returncode, done.stderr.strip()))
    with open(windows, newline='') as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise GatesError('%s: gate_values found no window' % windows)
    opened = [row['open'] == '1' for row in rows]
    chosen = [float(row['q_open'] if o else row['q_keep']) for row, o in zip(rows, opened)]
    return (100.0 * statistics.fmean(opened), statistics.fmean(chosen),
            statistics.fmean(float(row['realized']) for row in rows),
            statistics.fmean(float(row['q_open']) - float(row['q_keep']) for row in rows), len(rows))


def differing(graph, trainer):
    """The figures in which two evaluation tables differ."""
    return [column for column in COMPARED if graph[column] != trainer[column]]


def compared_text(graph, trainer):
    if trainer is None:
        return 'none'
    if trainer['episodes'] != graph['episodes']:
        return '%.2f (%d episodes)' % (trainer['return'], trainer['episodes'])
    return '%.2f %s' % (trainer['return'], 'DIFFERS' if differing(graph, trainer) else 'same')


def prepare(run_dir, args):
    """What one RUN_DIR's evaluations need, checked before any is started: (the weights, the
    evaluation episodes, tla_train's tables, the output directory). Under the run's lock (a
    campaign that holds it is still making the run), released before the evaluations."""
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
        config = rd.read_config(run_dir)
        if config.get('algo') not in ('tla', 'tla_tabular'):
            raise GatesError('%s: algo is %r; gates reads a TLA run (algo tla or tla_tabular)'
                             % (run_dir, config.get('algo')))
        gate_values_tool = load_gate_values()
        try:  # gate_values' own reading of the window's settings, before any evaluation is made
            gate_values_tool.window_settings(config, run_dir, args.max_action)
        except (gate_values_tool.InputError, gate_values_tool.Unusable) as e:
            raise GatesError('%s: %s' % (run_dir, e))
        episodes = episodes_of(config, args.episodes)
        tables = tla_train_tables(run_dir, weights)
    finally:
        os.close(lock)
    out = os.path.abspath(args.out or os.path.join(run_dir, 'gates', os.path.basename(weights)))
    if len(args.run_dirs) > 1 and args.out:
        out = os.path.join(out, layer_tables.run_name(run_dir))
    check_out(out, run_dir, weights)
    return weights, episodes, tables, out


def read_run(run_dir, args):
    """The three evaluations of one run: (the summary's lines, also written to <out>/gates.txt,
    whether a graph's figures differ from tla_train's, out)."""
    weights, episodes, tables, out = prepare(run_dir, args)
    os.makedirs(out, exist_ok=True)
    lines = ['%s, weights %s, %d episodes through the node graph' % (layer_tables.run_name(run_dir), weights, episodes),
             HEADER]
    differs = False
    for gate in GATES:
        made, graph = evaluate(run_dir, weights, gate, out, episodes, args.timeout)
        directory = os.path.join(out, gate)
        replace_directory(made, directory)
        opened, q_chosen, realized, q_gap, windows = gate_values(directory, args.max_action, args.timeout)
        trainer_path, trainer = tables[gate] or (None, None)
        differences = differing(graph, trainer) if trainer and trainer['episodes'] == graph['episodes'] else []
        lines.append('%-8s %8d %20s %20s %6.1f %7d %10.2f %10.2f %6.3f %10.2f' % (
            gate, graph['episodes'], '%.2f ± %.2f' % (graph['return'], graph['std']), compared_text(graph, trainer),
            opened, windows, q_chosen, realized, q_chosen / realized if realized else float('nan'), q_gap))
        if differences:
            differs = True
            lines.append('  gate %s: the graph\'s %s and tla_train\'s %s differ in %s' % (
                gate, os.path.join(directory, table_of(gate)), trainer_path, ', '.join(
                    '%s (%g against %g)' % (c, graph[c], trainer[c]) for c in differences)))
    with open(os.path.join(out, SUMMARY), 'w') as f:
        f.write('\n'.join(lines) + '\n')
    return lines, differs, out


def main(argv):
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split('\n\n')[0],
                                     epilog='columns: the graph\'s return, tla_train\'s (and whether every figure of '
                                            'the two tables but the AUC is the same), the share of windows opened, '
                                            'the mean over the windows of Q(chosen) and of the realized sum that '
                                            'followed (gate_values), their ratio, and the mean Q(open) - Q(keep). '
                                            'Exit status: 0 ok, 1 a run that could not be read or whose figures '
                                            'differ, 2 a command-line error.')
    parser.add_argument('run_dirs', nargs='+', metavar='RUN_DIR', help='finished TLA run directories')
    parser.add_argument('--weights', metavar='DIR',
                        help='evaluate these weights (a checkpoint: <run dir>/checkpoints/step_N) instead of the final '
                             'ones; tla_train\'s tables are those `tla_train --eval-only --weights` wrote beside them')
    parser.add_argument('--out', metavar='DIR',
                        help='where each gate\'s directory goes, replacing the one an earlier call made (default: '
                             '<run dir>/gates/<weights dir name>; with several runs, <out>/<env>/<algo>/seed<N>)')
    parser.add_argument('--episodes', type=int, help='evaluation episodes (default: the run\'s eval_episodes, as '
                                                     'tla_train\'s tables)')
    parser.add_argument('--max-action', type=float, metavar='A',
                        help='the env\'s action bound, for a run with a consistency penalty (gate_values charges it '
                             'per unit of |a - a_slow| / max_action)')
    parser.add_argument('--timeout', type=float, default=layer_tables.EVALUATION_SECONDS,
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
            lines, differs, out = read_run(run_dir, args)
            print('\n'.join(lines), flush=True)
            print('%s: wrote %s (%.0f s); beside it a directory per gate: its table, evaluation.bag, gate_values.txt, '
                  'windows.csv and roslaunch.log' % (PROG, os.path.join(out, SUMMARY), time.time() - started), flush=True)
            failed += differs
        except (GatesError, layer_tables.LayersError, OSError, ValueError) as e:
            print('%s: %s' % (PROG, e), file=sys.stderr, flush=True)
            failed += 1
    return 1 if failed else 0
