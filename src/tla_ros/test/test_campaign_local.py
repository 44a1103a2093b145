#!/usr/bin/env python3
"""The local backend's queue (scripts/tla_campaign/local.py) with stand-in processes: runs start in
the queue's order, --jobs at a time; the progress line counts the campaigns' runs, done and all,
also while a run has no length yet, and a finished run whose layers are evaluated once; a run that
fails is named at the end; a stop reaches every run going. No tla_train and no ROS
master needed."""
import contextlib
import io
import os
import signal
import sys
import time
import unittest
from types import SimpleNamespace

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts'))
from tla_campaign import local  # noqa: E402


class StandIn:
    """A run's process that ends after `polls` polls, at its last step, with `status`; one of a
    layers-only run (no process) is complete when it ends."""
    started = []
    stopped = []

    def __init__(self, queued, length, polls, status, layers_only):
        self.run, self.length, self.polls, self.status = queued.run, length, polls, status
        self.run_dir = '/nonexistent/' + queued.run.name
        self.from_step = 0
        self.popen = None if layers_only else SimpleNamespace(returncode=None)

    @classmethod
    def start(cls, run, run_dir, results_dir, tla_train, env, commit, backend, one_thread):
        cls.started.append(run.name)
        length, polls, status, layers_only = run.behaviour
        return cls(SimpleNamespace(run=run), length, polls, status, layers_only)

    def poll(self):
        self.polls -= 1
        if self.polls > 0:
            return None
        if self.popen is not None:
            self.popen.returncode = self.status
        return self.status == 0

    def stop(self):
        StandIn.stopped.append(self.run.name)
        self.polls = 0

    def wait(self):
        return self.poll()

    def evaluating_layers(self):
        return self.popen is None

    def steps(self):
        return self.length, 0 if self.polls > 0 and self.popen is not None else (self.length or 0)

    def steps_this_time(self):
        return 0 if self.popen is None else self.steps()[1]


def queued(name, length, polls, status=0, layers_only=False):
    run = SimpleNamespace(name=name, steps=length, behaviour=(length, polls, status, layers_only))
    return local.Queued(run, '/nonexistent/' + name, 'tla_train', {}, layers_only)


class LocalQueue(unittest.TestCase):
    def setUp(self):
        self.saved = (local.RunProcess, local.REPORT_SECONDS, local.time)
        # a progress line at every poll, and no waiting between polls
        local.RunProcess, local.REPORT_SECONDS = StandIn, 0.0
        local.time = SimpleNamespace(time=time.time, sleep=lambda seconds: None)
        StandIn.started, StandIn.stopped = [], []

    def tearDown(self):
        local.RunProcess, local.REPORT_SECONDS, local.time = self.saved

    def run_queue(self, run_count, todo, jobs):
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            status = local.run_local(run_count, todo, '/nonexistent', jobs, 'abc', True)
        return status, out.getvalue()

    def test_runs_start_in_order_and_the_progress_counts_runs(self):
        # five runs in all, one finished before; a run whose length is not known yet (None)
        todo = [queued('a/q/seed0', 3000, 3), queued('b/q/seed0', None, 5), queued('c/q/seed0', 2000, 2),
                queued('d/q/seed0', 1000, 1)]
        status, out = self.run_queue(5, todo, 2)
        self.assertEqual(status, 0, out)
        self.assertEqual(StandIn.started, ['a/q/seed0', 'b/q/seed0', 'c/q/seed0', 'd/q/seed0'])
        progress = [line for line in out.splitlines() if 'runs done; running' in line]
        self.assertTrue(progress, out)
        self.assertTrue(all(' of 5 runs done' in line for line in progress), progress)
        self.assertIn('campaign: 1 of 5 runs done; running: a/q/seed0 0/3000, b/q/seed0 0/?', progress[0])
        self.assertTrue(all(line.count('/seed0 ') <= 2 for line in progress), progress)  # --jobs 2
        self.assertIn('campaign: all runs done', out)

    def test_a_failed_run_is_named_and_the_others_go_on(self):
        status, out = self.run_queue(2, [queued('a/q/seed0', 10, 1, status=3), queued('b/q/seed0', 10, 1)], 1)
        self.assertEqual(status, 1, out)
        self.assertEqual(StandIn.started, ['a/q/seed0', 'b/q/seed0'])
        self.assertIn('campaign: a/q/seed0 failed (exit 3)', out)
        self.assertIn('all runs done, 1 failed: a/q/seed0', out)

    def test_a_finished_run_whose_layers_are_evaluated_is_not_counted_again(self):
        # three runs in all: a/ finished before, with its layers still to evaluate; b/ to make
        todo = [queued('a/tla/seed0', 1000, 3, layers_only=True), queued('b/tla/seed0', 2000, 4)]
        status, out = self.run_queue(3, todo, 2)
        self.assertEqual(status, 0, out)
        self.assertIn('campaign: evaluating the layers of a/tla/seed0, finished before', out)
        progress = [line for line in out.splitlines() if 'runs done; running' in line]
        self.assertIn('campaign: 2 of 3 runs done; running: a/tla/seed0 1000/1000 (its layers alone), '
                      'b/tla/seed0 0/2000', progress[0])
        self.assertIn('campaign: 2 of 3 runs done; running: b/tla/seed0 0/2000', '\n'.join(progress))
        self.assertIn('campaign: finished a/tla/seed0', out)

    def test_a_finished_run_another_process_holds_is_no_failure(self):
        saved = StandIn.__dict__['start']

        def start(run, *args):
            return None if run.name == 'a/tla/seed0' else saved.__get__(None, StandIn)(run, *args)
        StandIn.start = staticmethod(start)
        try:
            status, out = self.run_queue(2, [queued('a/tla/seed0', 10, 1, layers_only=True),
                                             queued('b/tla/seed0', 10, 1)], 2)
        finally:
            StandIn.start = saved
        self.assertEqual(status, 0, out)
        self.assertIn('campaign: a/tla/seed0 is being finished in another process; skipped', out)
        self.assertIn('campaign: all runs done\n', out)

    def test_a_stop_reaches_every_run_going_and_says_they_go_on(self):
        todo = [queued('a/q/seed0', 1000, 10 ** 6), queued('b/q/seed0', 1000, 10 ** 6), queued('c/q/seed0', 10, 1)]
        sleeps = []

        def sleep(seconds):  # the campaign is signalled during its third wait
            sleeps.append(seconds)
            if len(sleeps) == 3:
                os.kill(os.getpid(), signal.SIGTERM)
        local.time = SimpleNamespace(time=time.time, sleep=sleep)
        saved = signal.getsignal(signal.SIGTERM), signal.getsignal(signal.SIGINT)
        try:
            status, out = self.run_queue(3, todo, 2)
        finally:
            signal.signal(signal.SIGTERM, saved[0])
            signal.signal(signal.SIGINT, saved[1])
        self.assertEqual(status, 0, out)
        self.assertEqual(len(sleeps), 3, 'the campaign went on after its stop')
        self.assertEqual(StandIn.started, ['a/q/seed0', 'b/q/seed0'])
        self.assertEqual(StandIn.stopped, ['a/q/seed0', 'b/q/seed0'])
        self.assertIn('campaign: stopped; 2 runs were going, each goes on from its newest checkpoint next time', out)


if __name__ == '__main__':
    unittest.main()
