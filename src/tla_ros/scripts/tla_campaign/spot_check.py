"""The graph spot-check: for each env of a spec, its first run (first algorithm, first seed),
shortened, once through tla_train and once through the node graph (train.launch, sync mode), and
a check that both give the same episodes and the same final weights, bit for bit. The campaign's
runs go through tla_train alone; this is what says the graph would have computed the same."""
import filecmp
import os
import shutil
import subprocess
import time

import yaml

from . import launch as roslaunch
from . import run_dir as rd

PROG = 'campaign spot-check'
RECORD = 'spot_check.txt'  # in results/<env>/: the report's line on the env's spot-check


def read_rows(path):
    with open(path) as f:
        return f.read().strip().split('\n')


def first_runs(runs):
    """The first run of each env (with its variant), in the spec's order."""
    seen, chosen = set(), []
    for run in sorted(runs, key=lambda r: r.seed):
        if run.cell not in seen:
            seen.add(run.cell)
            chosen.append(run)
    return chosen


def spot_steps(run, steps):
    """The spot-check's length: the given one, or the run's start steps and 2,000 steps of learning."""
    if steps:
        return steps
    with open(run.config) as f:
        config = yaml.safe_load(f) or {}
    start = int(run.overrides.get('start_steps', config.get('start_steps', 1000)))
    return min(int(run.steps or start + 2000), start + 2000)


def check(run, work_dir, tla_train, steps, timeout):
    """Returns a list of the differences found (empty: the same bits)."""
    trainer, graph = os.path.join(work_dir, 'trainer'), os.path.join(work_dir, 'graph')
    shutil.rmtree(work_dir, ignore_errors=True)
    command = run.command(trainer, tla_train) + ['--set', 'steps=%d' % steps]
    done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    if done.returncode != 0:
        return ['tla_train failed (exit %d): %s' % (done.returncode, done.stdout[-2000:] + done.stderr[-2000:])]
    with open(os.path.join(work_dir, 'roslaunch.log'), 'w') as log:
        launch = roslaunch.Launch('tla_ros', 'train.launch', [
            'env:=' + run.env, 'algo:=' + run.algo, 'seed:=%d' % run.seed, 'steps:=%d' % steps,
            'config_file:=' + os.path.join(trainer, 'config.yaml'), 'run_dir:=' + graph, 'required:=false'], log)
    deadline = time.time() + timeout
    try:
        while not os.path.exists(os.path.join(graph, 'final_evaluation.txt')):
            if launch.poll() is not None or time.time() > deadline:
                return ['the graph run did not finish (see %s)' % os.path.join(work_dir, 'roslaunch.log')]
            time.sleep(0.5)
    finally:
        launch.stop()
    differences = []
    graph_rows, trainer_rows = read_rows(os.path.join(graph, 'episodes.csv')), read_rows(os.path.join(trainer, 'episodes.csv'))
    if graph_rows != trainer_rows:
        same = next((i for i, (a, b) in enumerate(zip(graph_rows, trainer_rows)) if a != b),
                    min(len(graph_rows), len(trainer_rows)))
        differences.append('episodes.csv: the graph has %d lines, tla_train %d; line %d differs'
                           % (len(graph_rows), len(trainer_rows), same + 1))
    for name in sorted(os.listdir(os.path.join(trainer, 'weights'))):
        a, b = os.path.join(trainer, 'weights', name), os.path.join(graph, 'weights', name)
        if not os.path.exists(b) or not filecmp.cmp(a, b, shallow=False):
            differences.append('weights/%s differs' % name)
    return differences


def record(results_dir, run, steps, differences, commit):
    """results/<env>/spot_check.txt: what was checked, where, and the verdict."""
    host, cpu, isa, coretype = rd.machine()
    os.makedirs(os.path.join(results_dir, run.cell), exist_ok=True)
    with open(os.path.join(results_dir, run.cell, RECORD), 'w') as f:
        f.write('%s, %d steps, commit %s, %s (%s, OPENBLAS_CORETYPE=%s): %s\n' % (
            run.name, steps, commit, cpu, isa, coretype or 'unset',
            'the graph and tla_train gave the same episodes and final weights, bit for bit' if not differences
            else 'they differ: ' + '; '.join(differences)))


def main(runs, work_root, tla_train, steps, timeout, results_dir, commit):
    failed = 0
    for run in first_runs(runs):
        length = spot_steps(run, steps)
        work_dir = os.path.join(work_root, run.name)
        started = time.time()
        differences = check(run, work_dir, tla_train, length, timeout)
        if results_dir:
            record(results_dir, run, length, differences, commit)
        if differences:
            failed += 1
            print('%s: %s, %d steps: DIFFERS: %s' % (PROG, run.name, length, '; '.join(differences)), flush=True)
        else:
            print('%s: %s, %d steps: the graph and tla_train agree bit for bit (%d episodes, the final weights; '
                  '%.0f s)' % (PROG, run.name, length, len(read_rows(os.path.join(work_dir, 'trainer', 'episodes.csv'))) - 1,
                           time.time() - started), flush=True)
    print('%s: %s' % (PROG, 'all agree' if not failed else '%d envs differ' % failed), flush=True)
    return 1 if failed else 0
