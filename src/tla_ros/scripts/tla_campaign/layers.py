"""Each layer of a finished TLA run alone: its final weights evaluated by tla_train --eval-only with
the gate held open at every window (the fast layer acts at every step) and held shut (the slow
layer alone), beside the learned gate's final evaluation. The two tables go into the run
directory (evaluation_gate_open.txt, evaluation_gate_closed.txt) and into its results beside its
other small files, where docs/results.md reads them. A campaign makes them as each TLA run
finishes (process.py), and for a finished run that has none when it starts again; `campaign
layers` makes them for any finished run directory."""
import argparse
import os
import subprocess
import time

from . import run_dir as rd

PROG = 'campaign layers'
GATES = rd.LAYER_GATES  # the fast layer alone, the slow layer alone
TABLES = rd.LAYER_TABLES
# An evaluation is seconds to minutes (ten time-limited episodes); one that takes longer has hung.
EVALUATION_SECONDS = 1800
# The columns of an evaluation table after its label (tla_core's format_table): the label has
# spaces of its own, so a row is read from its end.
COLUMNS = ['episodes', 'return', 'std', 'decisions', 'fast_steps', 'repetition', 'jerk', 'mmacs', 'length', 'auc']


class LayersError(Exception):
    pass


def gate_file(gate):
    return TABLES[GATES.index(gate)]


def missing(run_dir):
    """Whether a layer table of the run is still to be made."""
    return not all(os.path.exists(os.path.join(run_dir, table)) for table in TABLES)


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


class LayerEvaluation:
    """The evaluations of a finished TLA run's layers, one tla_train --eval-only process after the
    other, polled, so that a campaign goes on with its other runs, its progress and its stop
    while they are made. Each process's output goes to the run's campaign.log."""

    def __init__(self, run_dir, tla_train, again=False, env=None, timeout=EVALUATION_SECONDS, preexec_fn=None):
        """again: make the tables already made too; env: tla_train's environment (a campaign's
        snapshot needs its library path); preexec_fn: for tla_train's processes."""
        if not rd.finished(run_dir):
            raise LayersError('%s: not a finished run (no final_evaluation.txt)' % run_dir)
        try:
            algo = rd.read_config(run_dir).get('algo')
        except (OSError, ValueError) as e:
            raise LayersError('%s: its config cannot be read: %s' % (run_dir, e))
        if algo != 'tla':
            raise LayersError('%s: algo is %s; only a TLA run has two layers to hold apart' % (run_dir, algo))
        self.run_dir, self.tla_train, self.env = run_dir, tla_train, env
        self.timeout, self.preexec_fn = timeout, preexec_fn
        self.to_make = [gate for gate in GATES if again or not os.path.exists(self.path(gate))]
        self.process = self.gate = self.log = None

    def path(self, gate):
        return os.path.join(self.run_dir, gate_file(gate))

    def poll(self):
        """{gate: table} once every table is made, None while one is being made; LayersError for
        an evaluation that failed or took longer than the timeout (then stopped)."""
        if self.process is not None:
            if self.process.poll() is None:
                if time.monotonic() - self.started > self.timeout:
                    self.stop()
                    raise LayersError('%s: tla_train --eval-only with eval_gate=%s took more than %g s; stopped' % (
                        self.run_dir, self.gate, self.timeout))
                return None
            status = self.process.returncode
            output = self.output()
            self.process = None
            if status != 0:
                raise LayersError('%s: tla_train --eval-only with eval_gate=%s failed (exit %d): %s' % (
                    self.run_dir, self.gate, status, output))
        if self.to_make:
            self.start(self.to_make.pop(0))
            return None
        return {gate: read_table(self.path(gate)) for gate in GATES}

    def start(self, gate):
        command = [self.tla_train, '--eval-only', self.run_dir, '--set', 'eval_gate=' + gate]
        self.log = open(os.path.join(self.run_dir, 'campaign.log'), 'ab')
        self.log.write(('# campaign layers: %s\n' % ' '.join(command)).encode())
        self.log.flush()
        self.gate, self.log_offset, self.started = gate, self.log.tell(), time.monotonic()
        try:
            self.process = subprocess.Popen(command, stdout=self.log, stderr=subprocess.STDOUT, env=self.env,
                                            preexec_fn=self.preexec_fn)
        except BaseException:
            self.log.close()
            raise

    def output(self):
        """The end of what the last evaluation wrote (for its error message); closes its log."""
        self.log.close()
        try:
            with open(os.path.join(self.run_dir, 'campaign.log'), 'rb') as f:
                f.seek(self.log_offset)
                return f.read().decode(errors='replace').strip()[-400:]
        except OSError:
            return ''

    def stop(self):
        """Gives up the evaluation being made (tla_train writes a table whole, through a temporary
        it renames, so a killed evaluation leaves the earlier table or none)."""
        if self.process is not None:
            self.process.kill()
            self.process.wait()
            self.log.close()
            self.process = None


def evaluate_layers(run_dir, tla_train, again=False, env=None, timeout=EVALUATION_SECONDS, poll_seconds=0.2):
    """{gate: table} of the run's final weights with the gate held open and shut, waiting for
    them: a LayerEvaluation made to its end."""
    evaluation = LayerEvaluation(run_dir, tla_train, again, env, timeout)
    try:
        while True:
            tables = evaluation.poll()
            if tables is not None:
                return tables
            time.sleep(poll_seconds)
    finally:
        evaluation.stop()


def same_final_evaluation(run_dir, results):
    """Whether results holds this run's results (another run of the same name, from another spec,
    would have another final evaluation)."""
    try:
        with open(os.path.join(run_dir, 'final_evaluation.txt'), 'rb') as a, \
                open(os.path.join(results, 'final_evaluation.txt'), 'rb') as b:
            return a.read() == b.read()
    except OSError:
        return False


def evaluate_and_publish(run_dir, args):
    """One RUN_DIR of `campaign layers`, under the run's lock (a campaign that holds it is finishing
    the run, and evaluates its layers itself): whether its tables were made."""
    lock = rd.take_lock(run_dir) if os.path.isdir(run_dir) else None
    if lock is None:
        raise LayersError('%s: %s' % (run_dir, 'no such run directory' if not os.path.isdir(run_dir) else
                                      'a campaign holds this run (it evaluates its layers itself when it finishes '
                                      'it); skipped'))
    try:
        tables = evaluate_layers(run_dir, args.tla_train, args.again, args.env, args.timeout)
        learned = read_table(os.path.join(run_dir, 'final_evaluation.txt'))
        cells = ['%.2f ± %.2f' % (t['return'], t['std']) for t in (learned, tables['open'], tables['closed'])]
        print('%-36s %20s %20s %20s' % tuple([run_name(run_dir)] + cells))
        results = os.path.join(args.results_dir, run_name(run_dir))
        if same_final_evaluation(run_dir, results):
            rd.copy_results(run_dir, results, TABLES)
        else:
            print('%s: %s: %s holds no results of this run (its final_evaluation.txt is not the run\'s); the '
                  'tables stay in the run directory' % (PROG, run_name(run_dir), args.results_dir))
        return True
    finally:
        os.close(lock)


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
    if not args.timeout > 0:
        parser.error('--timeout: expected seconds > 0, got %g' % args.timeout)
    if not os.path.exists(args.tla_train):
        parser.error('--tla-train: no file %s (build the workspace first: catkin_make)' % args.tla_train)
    args.env = rd.snapshot_env(os.path.dirname(os.path.abspath(args.tla_train)))
    failed = 0
    print('%-36s %20s %20s %20s' % ('run', 'learned gate', 'fast layer alone', 'slow layer alone'))
    for run_dir in args.run_dirs:
        try:
            made = evaluate_and_publish(run_dir, args)
        except (LayersError, OSError) as e:
            print('%s: %s' % (PROG, e))
            made = False
        failed += not made
    return 1 if failed else 0
