"""Where each run of a campaign stands, read from its run directory without touching it (no lock
taken, nothing written), for a campaign that runs in the background or in another terminal:
finished (with its final return), running (the step its tla_train last logged, its rate and the
time it gives itself), stopped (the checkpoint it resumes from) or not started."""
import csv
import datetime
import os
import re

from . import run_dir as rd

# tla_train's progress line: "step 153574/1000000  51.2 steps/s  last eval 230.27  ETA 16542 s"
PROGRESS = re.compile(r'step (\d+)/(\d+)\s+([\d.]+) steps/s\s+last eval (\S+)\s+ETA (\d+) s')
# A running process brings its history row up to date every rd.HISTORY_SECONDS; a row left
# "running" for longer than this belongs to a campaign that was killed.
STALE_SECONDS = 6 * rd.HISTORY_SECONDS


def final_return(directory):
    try:
        with open(os.path.join(directory, 'progress.csv')) as f:
            rows = list(csv.DictReader(f))
        return float(rows[-1]['return_mean']) if rows else None
    except (OSError, KeyError, ValueError):
        return None


def last_progress(run_dir):
    """The last progress line tla_train wrote to the run's campaign.log, as a match, or None."""
    try:
        with open(os.path.join(run_dir, 'campaign.log'), 'rb') as f:
            f.seek(0, os.SEEK_END)
            f.seek(max(0, f.tell() - 8192))
            matches = list(PROGRESS.finditer(f.read().decode(errors='replace')))
    except OSError:
        return None
    return matches[-1] if matches else None


def is_running(run_dir, now):
    """Whether a process is making the run: its history's last row says running and was brought up
    to date lately."""
    history = os.path.join(run_dir, rd.HISTORY)
    rows = rd.read_history(run_dir)
    if not rows or rows[-1]['exit_status'] != rd.RUNNING:
        return False
    return now - os.path.getmtime(history) <= STALE_SECONDS


def run_status(run_dir, results_dir, now=None):
    """(state, text) of one run: state is finished, running, stopped or waiting."""
    now = now if now is not None else datetime.datetime.now().timestamp()
    for directory in (run_dir, results_dir):
        if rd.finished(directory):
            final = final_return(directory)
            return 'finished', 'finished' + (', final return %.2f' % final if final is not None else '')
    if not rd.started(run_dir):
        return 'waiting', 'not started'
    total = rd.run_steps(run_dir)[0]
    if is_running(run_dir, now):
        progress = last_progress(run_dir)
        if progress is None:
            return 'running', 'running, no step logged yet'
        step, length, rate, last_eval, eta = progress.groups()
        return 'running', 'running: step {:,} of {:,} ({:.0f} %), {} steps/s, last evaluation {}, {:.1f} h left'.format(
            int(step), int(length), 100.0 * int(step) / max(1, int(length)), rate, last_eval, int(eta) / 3600.0)
    step = rd.checkpoint_step(run_dir)
    return 'stopped', 'stopped: goes on from step {:,}{}'.format(step, ' of {:,}'.format(total) if total else '')
