"""The Slurm backend: a campaign's unfinished runs as one Slurm job array. Each array task runs one
run (`campaign slurm-task`), resuming from its newest checkpoint in the shared run directory, so
a task that is preempted, cancelled or requeued goes on where it stopped; submitting the same
spec again submits only what has not finished."""
import datetime
import os
import shlex
import signal
import subprocess
import sys
import time

from . import run_dir as rd
from .paths import SCRIPTS
from .process import ALREADY_FINISHED, RunProcess

PROG = 'campaign'


class SlurmError(Exception):
    pass


def slurm_command(args, **kwargs):
    try:
        done = subprocess.run(args, capture_output=True, text=True, timeout=120, **kwargs)
    except FileNotFoundError:
        raise SlurmError('%s: not found; install Debian\'s slurm-client (the Slurm backend submits with sbatch)'
                         % args[0])
    if done.returncode != 0:
        raise SlurmError('%s failed (exit %d): %s' % (' '.join(args), done.returncode, done.stderr.strip()))
    return done.stdout


def batch_script(name, count, jobs, cpus, slurm_dir, task_command):
    throttle = '%%%d' % jobs if jobs else ''
    return '\n'.join([
        '#!/bin/bash',
        '#SBATCH --job-name=tla-%s' % name,
        '#SBATCH --array=0-%d%s' % (count - 1, throttle),
        '#SBATCH --cpus-per-task=%d' % cpus,
        '#SBATCH --output=%s' % os.path.join(slurm_dir, '%A_%a.out'),
        '#SBATCH --open-mode=append',
        '#SBATCH --requeue',
        'exec ' + ' '.join(shlex.quote(part) for part in task_command),
        ''])


def submit(spec_path, name, runs, todo, runs_dir, results_dir, tla_train, jobs, cpus, sbatch_args, wait, commit,
           poll_seconds=30.0):
    """Submits todo as a job array; with wait, follows it to its end. Returns the exit status."""
    if not todo:
        print('%s: nothing to submit' % PROG, flush=True)
        return 0
    slurm_dir = os.path.join(runs_dir, 'slurm')
    os.makedirs(slurm_dir, exist_ok=True)
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime('%Y%m%dT%H%M%S')
    runs_file = os.path.join(slurm_dir, stamp + '.runs')
    with open(runs_file, 'w') as f:
        f.write(''.join(run.name + '\n' for run in todo))
    script = os.path.join(slurm_dir, stamp + '.sbatch')
    task = [sys.executable, os.path.join(SCRIPTS, 'campaign'),
            'slurm-task', os.path.abspath(spec_path), '--runs-file', runs_file, '--runs-dir', runs_dir,
            '--results-dir', results_dir, '--tla-train', tla_train, '--commit', commit,
            '--cpus-per-task', str(cpus)]
    with open(script, 'w') as f:
        f.write(batch_script(name, len(todo), jobs, cpus, slurm_dir, task))
    try:
        job = slurm_command(['sbatch', '--parsable'] + shlex.split(sbatch_args or '') + [script]).strip().split(';')[0]
    except SlurmError as e:
        print('%s: %s' % (PROG, e), file=sys.stderr, flush=True)
        return 1
    print('%s: submitted %d runs as Slurm job array %s (%s); follow it with `squeue -j %s`; the same command '
          'again submits what has not finished' % (PROG, len(todo), job, script, job), flush=True)
    if not wait:
        return 0
    while True:
        try:
            queued = slurm_command(['squeue', '-h', '-j', job, '-o', '%i %T']).split('\n')
        except SlurmError:
            queued = []  # squeue refuses a job id it no longer knows: the array has ended
        queued = [line for line in queued if line.strip()]
        done = sum(rd.finished(os.path.join(runs_dir, run.name)) for run in todo)
        if not queued:
            break
        running = [line.split()[0] for line in queued if line.split()[1:] == ['RUNNING']]
        print('%s: %d of %d runs done; %d tasks in the queue (%d running)' % (
            PROG, len(runs) - len(todo) + done, len(runs), len(queued), len(running)), flush=True)
        time.sleep(poll_seconds)
    failed = [run.name for run in todo if not rd.finished(os.path.join(runs_dir, run.name))]
    for run in todo:
        if run.name not in failed:  # the task copied them; again, in case it was killed after the run ended
            rd.publish_unless_locked(os.path.join(runs_dir, run.name), os.path.join(results_dir, run.name))
    print('%s: job array %s ended: %d of %d runs done%s' % (
        PROG, job, len(todo) - len(failed), len(todo), (', not finished: ' + ', '.join(failed)) if failed else ''),
        flush=True)
    return 1 if failed else 0


def run_task(runs_by_name, runs_file, runs_dir, results_dir, tla_train, commit, cpus):
    """In a Slurm array task: the run on line SLURM_ARRAY_TASK_ID of runs_file. Returns the exit status."""
    try:
        index = int(os.environ['SLURM_ARRAY_TASK_ID'])
        with open(runs_file) as f:
            name = f.read().split('\n')[index]
        run = runs_by_name[name]
    except (KeyError, ValueError, IndexError, OSError) as e:
        print('%s: slurm-task: no run for this task (%r): expected SLURM_ARRAY_TASK_ID to index %s'
              % (PROG, e, runs_file), file=sys.stderr)
        return 2
    env = rd.snapshot_env(os.path.dirname(tla_train))
    process = RunProcess.start(run, os.path.join(runs_dir, run.name), os.path.join(results_dir, run.name), tla_train,
                               env, commit, 'slurm', one_thread=cpus < 2)
    if process is None:
        print('%s: %s is running in another process' % (PROG, run.name), file=sys.stderr, flush=True)
        return 1
    if process is ALREADY_FINISHED:
        print('%s: %s has finished already' % (PROG, run.name), flush=True)
        return 0

    stopping = []  # preemption or scancel: the run stops; its checkpoint stays

    def stop(signum, frame):  # (the loop below stops the run: a handler that did could cut into a poll)
        stopping.append(signum)
    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGINT, stop)
    if process.popen is None:
        print('%s: %s finished before; evaluating its layers on %s' % (PROG, run.name, rd.machine()[0]), flush=True)
    else:
        print('%s: %s on %s from step %d' % (PROG, run.name, rd.machine()[0], process.from_step), flush=True)
    stopped = False
    while True:
        complete = process.poll()
        if complete is not None:
            break
        if stopping and not stopped:
            process.stop()
            stopped = True
        time.sleep(1.0)
    print('%s: %s %s' % (PROG, run.name, 'finished' if complete else 'stopped (exit %s)' % process.popen.returncode),
          flush=True)
    return 0 if complete else 1
