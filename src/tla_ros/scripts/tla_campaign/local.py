"""The local backend: the runs of one or more campaigns on this machine, as one queue, --jobs at
a time, with progress and an ETA every 30 s. SIGINT or SIGTERM stops the runs within a second or
so, and they go on from their newest checkpoint when the campaign starts again (a TLA run that
finished with its layers not yet evaluated gets them then)."""
import collections
import os
import signal
import time

from .process import ALREADY_FINISHED, RunProcess

PROG = 'campaign'
REPORT_SECONDS = 30.0


def eta_text(steps_made, elapsed, steps_left):
    """The time left at this invocation's own rate (steps resumed from a checkpoint were made
    earlier, and do not count)."""
    if steps_made <= 0 or elapsed <= 0:
        return 'not yet known'
    return '%.1f h' % (steps_left / (steps_made / elapsed) / 3600.0)


# A run to make: its spec's run, its directory, and the tla_train snapshot of its campaign with
# the environment that loads the snapshot's library; layers_only: a finished TLA run whose layers
# alone are still to be evaluated.
Queued = collections.namedtuple('Queued', 'run run_dir tla_train env layers_only', defaults=[False])


def run_local(run_count, todo, results_dir, jobs, commit, one_thread):
    """run_count: the runs of the campaigns, finished or not; todo: the Queued runs to make, in order.
    one_thread: start each run with its learner's updates on one thread (two runs at a time
    share the two cores best that way, docs/benchmarks.md)."""
    active, failed, stopping = [], [], []

    def stop(signum, frame):
        stopping.append(signum)
    signal.signal(signal.SIGINT, stop)
    signal.signal(signal.SIGTERM, stop)

    started = time.time()
    steps_made = 0  # by the processes of this invocation that ended
    last_report = 0.0
    pending = list(todo)
    layers_only = {queued.run.name for queued in todo if queued.layers_only}  # finished runs: not counted again
    finished_count = run_count - len(todo) + len(layers_only)
    while (pending or active) and not stopping:
        while pending and len(active) < jobs:
            queued = pending.pop(0)
            run = queued.run
            process = RunProcess.start(run, queued.run_dir, os.path.join(results_dir, run.name), queued.tla_train,
                                       queued.env, commit, 'local', one_thread)
            if process is None:
                if run.name in layers_only:  # finished; the process that holds it makes its layers
                    print('%s: %s is being finished in another process; skipped' % (PROG, run.name), flush=True)
                    continue
                print('%s: %s is running in another process; skipped' % (PROG, run.name), flush=True)
                failed.append(run.name)
                continue
            if process is ALREADY_FINISHED:
                finished_count += run.name not in layers_only
                print('%s: %s has finished in another process; its results are copied' % (PROG, run.name), flush=True)
                continue
            active.append(process)
            if process.popen is None:
                print('%s: evaluating the layers of %s, finished before' % (PROG, run.name), flush=True)
            else:
                print('%s: started %s%s' % (PROG, run.name, ' from step %d' % process.from_step
                                            if process.from_step else ''), flush=True)
        time.sleep(1.0)
        for process in list(active):
            if stopping:  # (a run that ends now starts no evaluation of its layers only to give it up)
                break
            complete = process.poll()
            if complete is None:
                continue
            active.remove(process)
            steps_made += process.steps_this_time()
            if complete:
                finished_count += process.run.name not in layers_only
                print('%s: finished %s' % (PROG, process.run.name), flush=True)
            else:
                failed.append(process.run.name)
                print('%s: %s failed (exit %s): see %s' % (PROG, process.run.name, process.popen.returncode,
                                                        os.path.join(process.run_dir, 'campaign.log')), flush=True)
        if time.time() - last_report >= REPORT_SECONDS and active:
            last_report = time.time()
            current, running_made, left = [], 0, 0
            for process in active:
                length, step = process.steps()
                current.append('%s %s/%s%s' % (process.run.name, step, length or '?',
                                               ' (its layers alone)' if process.evaluating_layers() else ''))
                running_made += process.steps_this_time()
                left += (length or 0) - step
            left += sum(queued.run.steps or 0 for queued in pending if not queued.layers_only)
            print('%s: %d of %d runs done; running: %s; ETA %s' % (
                PROG, finished_count, run_count, ', '.join(current),
                eta_text(steps_made + running_made, time.time() - started, left)), flush=True)
    if stopping:
        for process in active:
            process.stop()
        for process in active:
            process.wait()
        print('%s: stopped; %d runs were going, each goes on from its newest checkpoint next time' %
              (PROG, len(active)), flush=True)
        return 0
    print('%s: all runs done%s' % (PROG, (', %d failed: %s' % (len(failed), ', '.join(failed))) if failed else ''),
          flush=True)
    return 1 if failed else 0
