"""A campaign run's directory: whether it finished, how far it is, its lock, its history of
processes (which commit, which machine, how long), and the small files that go to results/."""
import csv
import datetime
import fcntl
import hashlib
import os
import platform
import re
import shutil
import subprocess
import tempfile

import yaml

from . import paths

# TLA's fast layer alone (the gate held open) and slow layer alone (held shut), from the final
# weights (campaign layers), where they have been evaluated.
LAYER_GATES = ('open', 'closed')
LAYER_TABLES = ['evaluation_gate_%s.txt' % gate for gate in LAYER_GATES]
# final_evaluation.txt last: it marks a results directory finished, so a copy cut short is not.
RESULT_FILES = ['config.yaml', 'progress.csv', 'episodes.csv', 'campaign_history.csv'] + LAYER_TABLES + [
    'final_evaluation.txt']
HISTORY = 'campaign_history.csv'
STARTED_FORMAT = '%Y-%m-%dT%H:%M:%SZ'  # the history's started_utc (UTC)
HISTORY_COLUMNS = ['started_utc', 'seconds', 'exit_status', 'from_step', 'commit', 'host', 'cpu', 'isa',
                   'openblas_coretype', 'backend']
# tla_train's progress line: "step 153574/1000000  51.2 steps/s  last eval 230.27  ETA 16542 s"
# ("last eval -" before the first evaluation, "ETA -" while no step is made)
PROGRESS = re.compile(r'step (\d+)/(\d+)\s+([\d.]+) steps/s\s+last eval (\S+)\s+ETA (\d+ s|-)')
PROGRESS_WINDOW = 16384  # bytes at the log's end that hold its last progress line
CHECKPOINT = re.compile(r'^step_(\d+)$')


def finished(run_dir):
    return os.path.exists(os.path.join(run_dir, 'final_evaluation.txt'))


def started(run_dir):
    return os.path.exists(os.path.join(run_dir, 'config.yaml'))


def replace_file(path, fill):
    """Writes path anew: fill(temporary) writes a temporary of its own beside it, which then
    replaces path. A reader, or a process killed mid-write, sees the old file or the new one and
    never half of one; two processes writing at once each replace the file whole."""
    directory, name = os.path.split(path)
    descriptor, temporary = tempfile.mkstemp(dir=directory, prefix='.%s.' % name)
    try:
        os.fchmod(descriptor, 0o644)
        os.close(descriptor)
        fill(temporary)
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise


def copy_results(run_dir, results_dir, names=RESULT_FILES):
    os.makedirs(results_dir, exist_ok=True)
    for name in names:
        source = os.path.join(run_dir, name)
        if os.path.exists(source):
            replace_file(os.path.join(results_dir, name), lambda temporary: shutil.copyfile(source, temporary))


def publish(run_dir, results_dir):
    """A finished run's results copied to results_dir, by the holder of the run's lock, with its
    history settled first (a campaign killed between the run's end and its last history write left
    the row running)."""
    settle_history(run_dir)
    copy_results(run_dir, results_dir)


def publish_unless_locked(run_dir, results_dir):
    """publish() under the run's lock. When another process holds the lock it is finishing the
    run, and publishes the results itself."""
    lock = take_lock(run_dir)
    if lock is None:
        return
    try:
        publish(run_dir, results_dir)
    finally:
        os.close(lock)


def checkpoint_step(run_dir):
    """The step of the run's newest complete checkpoint (where a resume goes on from), 0 if none."""
    steps = [0]
    resume = os.path.join(run_dir, 'resume')
    if os.path.isdir(resume):
        for name in os.listdir(resume):
            match = CHECKPOINT.match(name)
            if match and os.path.exists(os.path.join(resume, name, 'MANIFEST')):
                steps.append(int(match.group(1)))
    return max(steps)


def read_config(directory):
    """The config.yaml of a run directory (or of its results) as a mapping; ValueError naming the
    file when it is not one, OSError when it cannot be read."""
    path = os.path.join(directory, 'config.yaml')
    with open(path) as f:
        try:
            config = yaml.safe_load(f)
        except yaml.YAMLError as e:
            raise ValueError('%s: not YAML (%s)' % (path, str(e).replace('\n', ' ')))
    if not isinstance(config, dict):
        raise ValueError('%s: expected a mapping of config keys (algo: tla, steps: ...), got %s'
                         % (path, type(config).__name__))
    return config


def config_steps(directory):
    """The run's training steps, from its config.yaml; None when it has no readable record of them."""
    try:
        return int(read_config(directory)['steps'])
    except (OSError, KeyError, TypeError, ValueError):
        return None


def final_progress_row(directory):
    """The last row of a run's progress.csv (its final evaluation, once the run is finished) as a
    mapping of column to text, or None when it has no rows; OSError and csv.Error as reading raises
    them."""
    with open(os.path.join(directory, 'progress.csv'), newline='') as f:
        rows = list(csv.DictReader(f))
    return rows[-1] if rows else None


def last_progress(run_dir, log_offset=None):
    """The last progress line of the run's current process in campaign.log, as a PROGRESS match, or
    None: the log after log_offset (where the campaign that started the process began its part),
    or, for a reader that does not know it, after the campaign's "$ command" line that begins each
    process's part."""
    try:
        with open(os.path.join(run_dir, 'campaign.log'), 'rb') as f:
            f.seek(0, os.SEEK_END)
            start = max(log_offset or 0, f.tell() - PROGRESS_WINDOW)
            f.seek(start)
            text = f.read().decode(errors='replace')
    except OSError:
        return None
    if log_offset is None:
        marker = text.rfind('\n$ ')
        text = text[marker + 1:] if marker >= 0 else text
    matches = list(PROGRESS.finditer(text))
    return matches[-1] if matches else None


def run_steps(run_dir, log_offset=None):
    """The run's length (None if not known yet) and the last step its current process logged (0
    if none), as last_progress finds it."""
    progress = last_progress(run_dir, log_offset)
    return config_steps(run_dir), int(progress.group(1)) if progress else 0


def locked_here(run_dir):
    """Whether a process of this machine holds the run's lock (/proc/locks: it writes nothing, and
    unlike a probing flock it cannot take the lock from a campaign about to take it); None when
    this cannot be told."""
    try:
        st = os.stat(os.path.join(run_dir, 'campaign.lock'))
    except OSError:
        return False  # no campaign has taken it yet
    try:
        with open('/proc/locks') as f:
            locks = f.read()
    except OSError:
        return None
    # /proc/locks names a file by its filesystem's device, which on btrfs or an overlay is not
    # the st_dev that stat gives: the device of the mount that holds the file is accepted too.
    devices = {(os.major(st.st_dev), os.minor(st.st_dev)), mount_device(os.path.join(run_dir, 'campaign.lock'))}
    for fields in (line.split() for line in locks.splitlines()):
        if len(fields) > 5 and fields[1] == 'FLOCK':
            major, minor, inode = fields[5].split(':')
            if int(inode) == st.st_ino and (int(major, 16), int(minor, 16)) in devices:
                return True
    return False


def mount_device(path):
    """(major, minor) of the mount that holds path, from /proc/self/mountinfo; None if unknown."""
    path, best = os.path.realpath(path), (None, '')
    try:
        with open('/proc/self/mountinfo') as f:
            for line in f:
                fields = line.split()
                point = fields[4].replace('\\040', ' ')
                if (path == point or path.startswith(point.rstrip('/') + '/')) and len(point) >= len(best[1]):
                    major, minor = fields[2].split(':')
                    best = ((int(major), int(minor)), point)
    except (OSError, IndexError, ValueError):
        return None
    return best[0]


def take_lock(run_dir):
    """The run's lock, or None if a process holds it (a run left by a campaign that was killed
    goes on alone until it ends: it must not run twice). The run's process inherits it."""
    fd = os.open(os.path.join(run_dir, 'campaign.lock'), os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        os.close(fd)
        return None
    return fd


def machine():
    """(host, cpu model, widest vector ISA, OPENBLAS_CORETYPE) of this machine."""
    cpu, flags = platform.processor() or 'unknown', set()
    try:
        with open('/proc/cpuinfo') as f:
            for line in f:
                key, _, value = line.partition(':')
                if key.strip() == 'model name':
                    cpu = value.strip()
                elif key.strip() == 'flags':
                    flags = set(value.split())
                    break
    except OSError:
        pass
    isa = 'avx512' if 'avx512f' in flags else 'avx2' if 'avx2' in flags else 'sse'
    return platform.node(), cpu, isa, os.environ.get('OPENBLAS_CORETYPE', '')


def commit_of(path):
    """The git commit of the checkout that holds path (with -dirty when it has changes)."""
    try:
        out = subprocess.run(['git', '-C', path, 'describe', '--always', '--dirty', '--abbrev=12'],
                             capture_output=True, text=True, timeout=30)
        return out.stdout.strip() or 'unknown'
    except (OSError, subprocess.SubprocessError):
        return 'unknown'


RUNNING, KILLED = 'running', 'killed'
HISTORY_SECONDS = 10.0  # how often a running process's history row is brought up to date


class History:
    """One row of campaign_history.csv per process that ran the run: with the rows, the report
    says what the campaign cost, on which machines and commits. The row is written when the
    process starts (exit_status running) and its seconds kept up to date while it runs, so that a
    campaign killed outright (SIGKILL, a machine that stops) leaves the time up to its last update;
    the next process of the run, which holds the run's lock, marks such a row killed."""

    def __init__(self, run_dir, commit, backend):
        self.path = os.path.join(run_dir, HISTORY)
        self.commit, self.backend = commit, backend
        self.from_step = checkpoint_step(run_dir)
        self.start = datetime.datetime.now(datetime.timezone.utc)
        self.rows = running_rows_killed(read_history(run_dir))
        host, cpu, isa, coretype = machine()
        self.rows.append(dict(zip(HISTORY_COLUMNS, [self.start.strftime(STARTED_FORMAT), '0.0', RUNNING,
                                                    self.from_step, commit, host, cpu, isa, coretype, backend])))
        self.write()

    def update(self):
        """The process is still running: its seconds so far."""
        self.rows[-1]['seconds'] = '%.1f' % self.seconds()
        self.write()

    def end(self, exit_status):
        self.rows[-1]['seconds'] = '%.1f' % self.seconds()
        self.rows[-1]['exit_status'] = exit_status
        self.write()

    def seconds(self):
        return (datetime.datetime.now(datetime.timezone.utc) - self.start).total_seconds()

    def write(self):
        write_history(self.path, self.rows)


def running_rows_killed(rows):
    """The history's rows as the process holding the run's lock sees them: a row still running
    belongs to a process whose campaign was killed before it could say how the process ended."""
    for row in rows:
        if row['exit_status'] == RUNNING:
            row['exit_status'] = KILLED
    return rows


def settle_history(run_dir):
    """For the holder of the run's lock, when the run has finished and will not run again: marks
    killed the row of a process whose campaign was killed after the run finished and before it
    wrote how the process ended."""
    path = os.path.join(run_dir, HISTORY)
    rows = read_history(run_dir)
    if any(row['exit_status'] == RUNNING for row in rows):
        write_history(path, running_rows_killed(rows))


def write_history(path, rows):
    def fill(temporary):
        with open(temporary, 'w', newline='') as f:
            writer = csv.DictWriter(f, fieldnames=HISTORY_COLUMNS)
            writer.writeheader()
            writer.writerows(rows)
    replace_file(path, fill)


def read_history(run_dir):
    path = os.path.join(run_dir, HISTORY)
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def snapshot_binaries(tla_train, bin_dir):
    """Copies tla_train and the tla_core library beside it into a directory of bin_dir named after
    their contents, so that neither a rebuild nor another campaign's snapshot changes the code a
    campaign's runs are made with (its history records its own commit). Returns (tla_train's copy,
    the environment that makes it load the library's copy)."""
    os.makedirs(bin_dir, exist_ok=True)
    libraries = []
    try:
        out = subprocess.run(['ldd', tla_train], capture_output=True, text=True, timeout=30).stdout
        libraries = [m.group(1) for m in re.finditer(r'libtla_\S+ => (\S+)', out)]
    except (OSError, subprocess.SubprocessError):
        pass
    sources = [tla_train] + libraries
    digest = hashlib.sha256()
    for source in sources:
        digest.update(os.path.basename(source).encode() + b'\0')
        with open(source, 'rb') as f:
            digest.update(f.read())
    snapshot = os.path.join(bin_dir, digest.hexdigest()[:16])
    if not os.path.isdir(snapshot):
        # Filled under a name of its own, then renamed: a campaign never sees half a snapshot,
        # and of two that make the same one at once, the second keeps the first's.
        temporary = tempfile.mkdtemp(dir=bin_dir, prefix='.snapshot.')
        try:
            for source in sources:
                shutil.copy2(source, temporary)
            os.chmod(temporary, 0o755)
            os.rename(temporary, snapshot)
        except OSError:
            shutil.rmtree(temporary, ignore_errors=True)
            if not os.path.isdir(snapshot):
                raise
    return os.path.join(snapshot, os.path.basename(tla_train)), snapshot_env(snapshot)


def snapshot_env(bin_dir):
    """The environment in which a binary of bin_dir loads the libraries copied beside it."""
    env = dict(os.environ)
    env['LD_LIBRARY_PATH'] = bin_dir + (':' + env['LD_LIBRARY_PATH'] if env.get('LD_LIBRARY_PATH') else '')
    if paths.MODELS_DIR and os.path.isdir(paths.MODELS_DIR) and 'TLA_MODEL_DIR' not in env:
        env['TLA_MODEL_DIR'] = paths.MODELS_DIR
    return env
