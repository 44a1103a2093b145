"""Where each run of a campaign stands, read from its run directory without touching it (no lock
taken, nothing written), for a campaign that runs in the background or in another terminal:
finished (with its final return), running (the step its tla_train last logged, its rate and the
time it gives itself), stopped (the checkpoint it resumes from, and why it stopped) or not
started."""
import csv
import datetime
import os
import re

from . import run_dir as rd

# tla_train's progress line: "step 153574/1000000  51.2 steps/s  last eval 230.27  ETA 16542 s"
# ("last eval -" before the first evaluation, "ETA -" while no step is made)
PROGRESS = re.compile(r'step (\d+)/(\d+)\s+([\d.]+) steps/s\s+last eval (\S+)\s+ETA (\d+ s|-)')
# A running run's files change at least every rd.HISTORY_SECONDS (its history row) or every few
# seconds (tla_train's progress lines in campaign.log, even while its campaign is busy with
# another run); a run whose files are older than this has no process.
STALE_SECONDS = 6 * rd.HISTORY_SECONDS


def final_return(directory):
    try:
        with open(os.path.join(directory, 'progress.csv')) as f:
            rows = list(csv.DictReader(f))
        return float(rows[-1]['return_mean']) if rows else None
    except (OSError, KeyError, ValueError, csv.Error):
        return None


def last_progress(run_dir):
    """The last progress line the run's current process wrote to campaign.log (after the campaign's
    "$ command" line that starts each process's part), as a match, or None."""
    try:
        with open(os.path.join(run_dir, 'campaign.log'), 'rb') as f:
            f.seek(0, os.SEEK_END)
            f.seek(max(0, f.tell() - 16384))
            text = f.read().decode(errors='replace')
    except OSError:
        return None
    start = text.rfind('\n$ ')
    matches = list(PROGRESS.finditer(text[start + 1:] if start >= 0 else text))
    return matches[-1] if matches else None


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
        last_status = rows[-1].get('exit_status') if rows else None
    except (OSError, csv.Error) as e:
        return 'unknown', 'its history cannot be read: %s' % e
    fresh = now - max(modified(os.path.join(run_dir, rd.HISTORY)), modified(os.path.join(run_dir, 'campaign.log')))
    if last_status == rd.RUNNING and fresh <= STALE_SECONDS:
        progress = last_progress(run_dir)
        if progress is None:
            return 'running', 'running, no step logged yet'
        step, length, rate, last_eval, eta = progress.groups()
        left = hours_text(int(eta.split()[0])) + ' left' if eta != '-' else 'no step made lately'
        return 'running', 'running: step {:,} of {:,} ({:.0f} %), {} steps/s, last evaluation {}, {}'.format(
            int(step), int(length), 100.0 * int(step) / max(1, int(length)), rate,
            last_eval if last_eval != '-' else 'none yet', left)
    total = rd.run_steps(run_dir)[0]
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
