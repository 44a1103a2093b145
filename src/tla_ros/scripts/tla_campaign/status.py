"""Where each run of a campaign stands, read from its run directory without touching it (no lock
taken, nothing written), for a campaign that runs in the background or in another terminal:
finished (with its final return), running (the step its tla_train last logged, its rate and the
time it gives itself), stopped (the checkpoint it resumes from, and why it stopped) or not
started."""
import csv
import datetime
import os

from . import run_dir as rd

# A running run's files change at least every rd.HISTORY_SECONDS (its history row) or every few
# seconds (tla_train's progress lines in campaign.log). A run whose lock no process of this
# machine holds, and whose files are older than this, has no process (one on another machine,
# through a shared run directory, is told by its files alone).
STALE_SECONDS = 6 * rd.HISTORY_SECONDS


def final_return(directory):
    try:
        row = rd.final_progress_row(directory)
        return float(row['return_mean']) if row else None
    except (OSError, KeyError, ValueError, csv.Error):
        return None


def modified(path):
    try:
        return os.path.getmtime(path)
    except OSError:
        return 0.0


def hours_text(seconds):
    return '%.1f h' % (seconds / 3600.0) if seconds >= 3600 else '%d min' % round(seconds / 60.0)


def run_status(run_dir, results_dir, now=None):
    """(state, text) of one run: state is finished, running, stopped, waiting or unknown."""
    now = now if now is not None else datetime.datetime.now().timestamp()
    for directory in (run_dir, results_dir):
        if rd.finished(directory):
            final = final_return(directory)
            return 'finished', 'finished' + (', final return %.2f' % final if final is not None else '')
    if not rd.started(run_dir):
        return 'waiting', 'not started'
    try:
        rows = rd.read_history(run_dir)
        last_status = (rows[-1].get('exit_status') or None) if rows else None
    except (OSError, ValueError, csv.Error) as e:  # (a history that is not UTF-8 is a ValueError)
        return 'unknown', 'its history cannot be read: %s' % e
    age = now - max(modified(os.path.join(run_dir, rd.HISTORY)), modified(os.path.join(run_dir, 'campaign.log')))
    if rd.locked_here(run_dir) or (last_status == rd.RUNNING and age <= STALE_SECONDS):
        progress = rd.last_progress(run_dir)
        if progress is None:
            return 'running', 'running, no step logged yet'
        step, length, rate, last_eval, eta = progress.groups()
        left = hours_text(int(eta.split()[0])) + ' left' if eta != '-' else 'no step made lately'
        return 'running', 'running: step {:,} of {:,} ({:.0f} %), {} steps/s, last evaluation {}, {}'.format(
            int(step), int(length), 100.0 * int(step) / max(1, int(length)), rate,
            last_eval if last_eval != '-' else 'none yet', left)
    total = rd.config_steps(run_dir)
    if last_status in (rd.RUNNING, rd.KILLED):
        ended = 'its campaign was killed'
    elif last_status in (None, '0'):
        ended = None
    elif last_status.startswith('-'):
        ended = 'its process was stopped by signal %s' % last_status[1:]
    else:
        ended = 'its last process failed with exit status %s' % last_status
    return 'stopped', 'stopped{}: goes on from step {:,}{}'.format(
        ' (%s)' % ended if ended else '', rd.checkpoint_step(run_dir), ' of {:,}'.format(total) if total else '')
