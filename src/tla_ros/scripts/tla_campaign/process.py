"""One run's tla_train process: it holds the run's lock, appends its output to campaign.log, and
when it ends it adds a row to the run's history and copies a finished run's small files to the
results directory; for a TLA run it then evaluates each layer alone (campaign layers) and copies
those two tables too. The caller polls it, so that one run's end holds up no other."""
import ctypes
import os
import signal
import subprocess
import time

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
    """A run being made: its tla_train process, then, for a finished TLA run, the evaluations of
    its layers (layers.LayerEvaluation); the caller polls it until it says how the run ended.
    Without a process (popen None) it only evaluates the layers of a run finished before."""

    def __init__(self, run, run_dir, results_dir, lock, tla_train, env, popen=None, log=None, history=None,
                 log_offset=None):
        self.run, self.run_dir, self.results_dir = run, run_dir, results_dir
        self.popen, self.log, self.history = popen, log, history
        self.log_offset, self.lock = log_offset, lock
        self.tla_train, self.env = tla_train, env  # this campaign's snapshot, for the run's layers
        self.from_step = history.from_step if history else rd.checkpoint_step(run_dir)
        self.training = popen is not None  # its process has not ended yet
        self.complete = popen is None  # a process that ends well makes it complete
        self.end_step = None if self.training else rd.config_steps(run_dir) or 0
        self.layer_evaluation = None
        self.stopping = False
        self.last_history = time.monotonic()

    @classmethod
    def start(cls, run, run_dir, results_dir, tla_train, env, commit, backend, one_thread):
        """The run's process; None when another process holds the run's lock; ALREADY_FINISHED
        when the run has finished (in another process) since the caller looked: its results are
        copied, and it must not run again, since a resume would take it back to its last
        checkpoint. A finished TLA run without its layer tables (a stop came before they were
        made) gets a RunProcess that makes them."""
        os.makedirs(run_dir, exist_ok=True)
        lock = rd.take_lock(run_dir)
        if lock is None:
            return None
        try:
            if rd.finished(run_dir):
                rd.publish(run_dir, results_dir)
                if run.algo == 'tla' and layers.missing(run_dir):
                    process = cls(run, run_dir, results_dir, lock, tla_train, env)
                    process.start_layers()
                    return process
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
        return cls(run, run_dir, results_dir, lock, tla_train, env, popen, log, history, log_offset)

    def poll(self):
        """None while the run's process or the evaluation of its layers goes on; then whether the
        run is complete (its results copied). The run's lock is released only then, after its
        history and results are written."""
        if self.lock is None:
            return self.complete
        try:
            if self.training:
                if self.popen.poll() is None:
                    if time.monotonic() - self.last_history >= rd.HISTORY_SECONDS:
                        self.last_history = time.monotonic()
                        self.history.update()
                    return None
                self.end_training()
                if self.complete and not self.stopping:
                    self.start_layers()
            if self.layer_evaluation is not None and not self.layers_done():
                return None
        except BaseException:
            self.release()
            raise
        self.release()
        return self.complete

    def wait(self, poll_seconds=0.2):
        """Polls the run until it says how it ended."""
        while True:
            complete = self.poll()
            if complete is not None:
                return complete
            time.sleep(poll_seconds)

    def stop(self):
        """The run's process is asked to end (it goes on from its newest checkpoint next time), and
        an evaluation of its layers is given up (the next campaign makes it); wait() then says how
        the run ended."""
        self.stopping = True
        if self.training and self.popen.poll() is None:
            self.popen.terminate()
        if self.layer_evaluation is not None:
            self.layer_evaluation.stop()
            self.layer_evaluation = None
            self.note('given up at the campaign\'s stop; the campaign makes them when it starts again')

    def end_training(self):
        self.end_step = max(rd.run_steps(self.run_dir, self.log_offset)[1], self.from_step)
        self.training = False
        self.log.close()
        self.history.end(self.popen.returncode)
        self.complete = self.popen.returncode == 0 and rd.finished(self.run_dir)
        if self.complete:
            rd.copy_results(self.run_dir, self.results_dir)

    def start_layers(self):
        """TLA's fast and slow layers alone from the final weights, for the results. Layers that
        cannot be made, whatever the reason, are said in campaign.log; the run is finished all
        the same, and `campaign layers` can make them later."""
        if self.run.algo != 'tla':
            return
        try:
            self.layer_evaluation = layers.LayerEvaluation(self.run_dir, self.tla_train, env=self.env,
                                                           preexec_fn=end_with(os.getpid()))
        except Exception as e:  # best effort: nothing here may stop the campaign
            self.note(e)

    def layers_done(self):
        """Whether the evaluation of the layers has ended (made and copied, or said why not)."""
        try:
            if self.layer_evaluation.poll() is None:
                return False
            rd.copy_results(self.run_dir, self.results_dir, layers.TABLES)
        except Exception as e:  # best effort: nothing here may stop the campaign
            self.layer_evaluation.stop()
            self.note(e)
        self.layer_evaluation = None
        return True

    def note(self, text):
        try:
            with open(os.path.join(self.run_dir, 'campaign.log'), 'a') as log:
                log.write('# campaign layers: %s\n' % text)
        except OSError:
            pass

    def release(self):
        if self.lock is not None:
            os.close(self.lock)
            self.lock = None

    def evaluating_layers(self):
        return self.layer_evaluation is not None

    def steps_this_time(self):
        """Steps the process has made since it started (a resumed run started at its checkpoint)."""
        return max(0, self.steps()[1] - self.from_step) if self.popen is not None else 0

    def steps(self):
        """(the run's length, the step its process reached: at least the checkpoint it started from)."""
        if not self.training:
            return rd.config_steps(self.run_dir), self.end_step
        total, step = rd.run_steps(self.run_dir, self.log_offset)
        return total, max(step, self.from_step)
