"""Each layer of a finished TLA run alone: its final weights evaluated by tla_train --eval-only with
the gate held open at every window (the fast layer acts at every step) and held shut (the slow
layer alone), beside the learned gate's final evaluation. The two tables go into the run
directory (evaluation_gate_open.txt, evaluation_gate_closed.txt) and into its results beside its
other small files, where docs/results.md reads them. A campaign makes them as each TLA run
finishes (process.py); `campaign layers` makes them for a run finished before."""
import argparse
import os
import subprocess

import yaml

from . import run_dir as rd

PROG = 'campaign layers'
GATES = ('open', 'closed')  # the fast layer alone, the slow layer alone
# An evaluation is seconds to minutes (ten time-limited episodes); one that takes longer has hung.
EVALUATION_SECONDS = 1800
# The columns of an evaluation table after its label (tla_core's format_table): the label has
# spaces of its own, so a row is read from its end.
COLUMNS = ['episodes', 'return', 'std', 'decisions', 'fast_steps', 'repetition', 'jerk', 'mmacs', 'length', 'auc']


class LayersError(Exception):
    pass


def gate_file(gate):
    return 'evaluation_gate_%s.txt' % gate


TABLES = [gate_file(gate) for gate in GATES]


def read_table(path):
    """The figures of an evaluation table's one row: {column: float}."""
    with open(path) as f:
        rows = [line.split() for line in f.read().splitlines()[1:] if line.strip()]
    if len(rows) != 1 or len(rows[0]) < len(COLUMNS) + 1:
        raise LayersError('%s: expected a header and one row of %d figures' % (path, len(COLUMNS)))
    try:
        return dict(zip(COLUMNS, (float(v) for v in rows[0][-len(COLUMNS):])))
    except ValueError:
        raise LayersError('%s: its row does not end in %d numbers' % (path, len(COLUMNS)))


def run_name(run_dir):
    """<env>[-<variant>]/<algo>/seed<N>: a run directory's last three parts, as the results name it."""
    parts = os.path.abspath(run_dir).split(os.sep)
    return '/'.join(parts[-3:])


def evaluate_layers(run_dir, tla_train, again=False, env=None, timeout=EVALUATION_SECONDS, preexec_fn=None):
    """{gate: table} of the run's final weights with the gate held open and shut; an evaluation
    already made is read, not made again, unless again. env: tla_train's environment (a campaign's
    snapshot needs its library path); preexec_fn: for tla_train's process."""
    if not rd.finished(run_dir):
        raise LayersError('%s: not a finished run (no final_evaluation.txt)' % run_dir)
    with open(os.path.join(run_dir, 'config.yaml')) as f:
        algo = (yaml.safe_load(f) or {}).get('algo')
    if algo != 'tla':
        raise LayersError('%s: algo is %s; only a TLA run has two layers to hold apart' % (run_dir, algo))
    tables = {}
    for gate in GATES:
        path = os.path.join(run_dir, gate_file(gate))
        if again or not os.path.exists(path):
            try:
                done = subprocess.run([tla_train, '--eval-only', run_dir, '--set', 'eval_gate=' + gate],
                                      capture_output=True, text=True, env=env, timeout=timeout, preexec_fn=preexec_fn)
            except subprocess.TimeoutExpired:
                raise LayersError('%s: tla_train --eval-only with eval_gate=%s took more than %d s; stopped' % (
                    run_dir, gate, timeout))
            if done.returncode != 0:
                raise LayersError('%s: tla_train --eval-only with eval_gate=%s failed (exit %d): %s' % (
                    run_dir, gate, done.returncode, (done.stderr or done.stdout).strip()[-400:]))
        tables[gate] = read_table(path)
    return tables


def same_final_evaluation(run_dir, results):
    """Whether results holds this run's results (another run of the same name, from another spec,
    would have another final evaluation)."""
    try:
        with open(os.path.join(run_dir, 'final_evaluation.txt'), 'rb') as a, \
                open(os.path.join(results, 'final_evaluation.txt'), 'rb') as b:
            return a.read() == b.read()
    except OSError:
        return False


def main(argv, results_default, tla_train_default):
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split('\n\n')[0])
    parser.add_argument('run_dirs', nargs='+', metavar='RUN_DIR', help='finished TLA run directories')
    parser.add_argument('--results-dir', default=results_default,
                        help='where the runs\' results are (default: the workspace\'s results/); the two tables '
                             'are copied to <results-dir>/<env>[-<variant>]/<algo>/seed<N>/ when it is there')
    parser.add_argument('--tla-train', default=tla_train_default,
                        help='the tla_train binary (default: the workspace\'s; a campaign snapshot\'s, '
                             '<runs-dir>/bin/<hash>/tla_train, loads the library beside it)')
    parser.add_argument('--again', action='store_true', help='evaluate again where the tables are already made')
    parser.add_argument('--timeout', type=float, default=EVALUATION_SECONDS,
                        help='seconds for each evaluation (default %(default)s)')
    args = parser.parse_args(argv)
    if not os.path.exists(args.tla_train):
        parser.error('--tla-train: no file %s (build the workspace first: catkin_make)' % args.tla_train)
    env = rd.snapshot_env(os.path.dirname(os.path.abspath(args.tla_train)))
    failed = 0
    print('%-36s %20s %20s %20s' % ('run', 'learned gate', 'fast layer alone', 'slow layer alone'))
    for run_dir in args.run_dirs:
        try:
            tables = evaluate_layers(run_dir, args.tla_train, args.again, env, args.timeout)
            learned = read_table(os.path.join(run_dir, 'final_evaluation.txt'))
        except (LayersError, OSError) as e:
            print('%s: %s' % (PROG, e))
            failed += 1
            continue
        cells = ['%.2f ± %.2f' % (t['return'], t['std']) for t in (learned, tables['open'], tables['closed'])]
        print('%-36s %20s %20s %20s' % tuple([run_name(run_dir)] + cells))
        results = os.path.join(args.results_dir, run_name(run_dir))
        if same_final_evaluation(run_dir, results):
            rd.copy_results(run_dir, results, TABLES)
        else:
            print('%s: %s: %s holds no results of this run (its final_evaluation.txt is not the run\'s); the '
                  'tables stay in the run directory' % (PROG, run_name(run_dir), args.results_dir))
    return 1 if failed else 0
