"""One run's tla_train process: it holds the run's lock, appends its output to campaign.log, and
when it ends it adds a row to the run's history and copies a finished run's small files to the
results directory; for a TLA run it then evaluates each layer alone (campaign layers) and copies
those two tables too."""
import ctypes
import os
import signal
import subprocess

from . import layers
from . import run_dir as rd


def end_with(parent):
    """What the run's process does before it starts: it gets SIGTERM when the campaign's process
    (parent) ends, however it ends; a campaign that ended before this, in the instant after the
    fork, has no run left going alone either."""
    def preexec():
        ctypes.CDLL('libc.so.6', use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
        if os.getppid() != parent:
            os._exit(1)
    return preexec


ALREADY_FINISHED = 'already finished'  # RunProcess.start's answer for a run finished since the caller looked


class RunProcess:
    def __init__(self, run, run_dir, results_dir, popen, log, history, log_offset, lock, tla_train, env):
        self.run, self.run_dir, self.results_dir = run, run_dir, results_dir
        self.popen, self.log, self.history = popen, log, history
        self.log_offset, self.lock = log_offset, lock
        self.tla_train, self.env = tla_train, env  # this campaign's snapshot, for the run's layers

    @classmethod
    def start(cls, run, run_dir, results_dir, tla_train, env, commit, backend, one_thread):
        """The run's process; None when another process holds the run's lock; ALREADY_FINISHED
        when the run has finished (in another process) since the caller looked: its results are
        copied, and it must not run again, since a resume would take it back to its last
        checkpoint."""
        os.makedirs(run_dir, exist_ok=True)
        lock = rd.take_lock(run_dir)
        if lock is None:
            return None
        try:
            if rd.finished(run_dir):
                rd.publish(run_dir, results_dir)
                os.close(lock)
                return ALREADY_FINISHED
            command = run.command(run_dir, tla_train)
            if one_thread and '--resume' not in command:
                command += ['--set', 'parallel_updates=false']
            history = rd.History(run_dir, commit, backend)
            log = open(os.path.join(run_dir, 'campaign.log'), 'a')
            log.write('$ %s\n# commit %s, from step %d\n' % (' '.join(command), commit, history.from_step))
            log.flush()
            log_offset = log.tell()
            # The run's process holds the lock too, so that a campaign killed outright leaves the
            # run locked until its process ends.
            popen = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, pass_fds=[lock], env=env,
                                     preexec_fn=end_with(os.getpid()))
        except BaseException:
            os.close(lock)
            raise
        return cls(run, run_dir, results_dir, popen, log, history, log_offset, lock, tla_train, env)

    def finish(self):
        """After the process ended: True when the run is complete (its results copied). The run's
        lock is released only then, after its history and results are written."""
        try:
            self.log.close()
            self.history.end(self.popen.returncode)
            complete = self.popen.returncode == 0 and rd.finished(self.run_dir)
            if complete:
                rd.copy_results(self.run_dir, self.results_dir)
                if self.run.algo == 'tla' and self.evaluate_layers():
                    rd.copy_results(self.run_dir, self.results_dir, layers.TABLES)
            return complete
        finally:
            if self.lock is not None:
                os.close(self.lock)
                self.lock = None

    def evaluate_layers(self):
        """TLA's fast and slow layers alone from the final weights, for the results: whether they
        were made. One that cannot be made, whatever the reason, is said in campaign.log; the run
        is finished all the same, and `campaign layers` can make it later."""
        try:
            layers.evaluate_layers(self.run_dir, self.tla_train, env=self.env, preexec_fn=end_with(os.getpid()))
            return True
        except Exception as e:  # best effort: nothing here may stop the campaign
            with open(os.path.join(self.run_dir, 'campaign.log'), 'a') as log:
                log.write('# campaign layers: %s\n' % e)
            return False

    def steps_this_time(self):
        """Steps the process has made since it started (a resumed run started at its checkpoint)."""
        return max(0, self.steps()[1] - self.history.from_step)

    def steps(self):
        """(the run's length, the step its process reached: at least the checkpoint it started from)."""
        total, step = rd.run_steps(self.run_dir, self.log_offset)
        return total, max(step, self.history.from_step)
