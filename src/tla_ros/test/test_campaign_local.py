#!/usr/bin/env python3
"""The local backend's queue (scripts/tla_campaign/local.py) with stand-in processes: runs start in
the queue's order, --jobs at a time; the progress line counts the campaigns' runs, done and all,
also while a run has no length yet; a run that fails is named at the end. No tla_train and no ROS
master needed."""
import contextlib
import io
import os
import sys
import time
import unittest
from types import SimpleNamespace

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts'))
from tla_campaign import local  # noqa: E402


class StandIn:
    """A run's process that ends after `polls` polls, at its last step, with `status`."""
    started = []

    def __init__(self, queued, length, polls, status):
        self.run, self.length, self.polls, self.status = queued.run, length, polls, status
        self.run_dir = '/nonexistent/' + queued.run.name
        self.history = SimpleNamespace(from_step=0, update=lambda: None)
        self.popen = SimpleNamespace(poll=self.poll, returncode=None, terminate=lambda: None, wait=lambda: None)

    @classmethod
    def start(cls, run, run_dir, results_dir, tla_train, env, commit, backend, one_thread):
        cls.started.append(run.name)
        length, polls, status = run.behaviour
        return cls(SimpleNamespace(run=run), length, polls, status)

    def poll(self):
        self.polls -= 1
        if self.polls <= 0:
            self.popen.returncode = self.status
        return self.popen.returncode

    def steps(self):
        return self.length, 0 if self.popen.returncode is None else (self.length or 0)

    def steps_this_time(self):
        return self.steps()[1]

    def finish(self):
        return self.status == 0


def queued(name, length, polls, status=0):
    run = SimpleNamespace(name=name, steps=length, behaviour=(length, polls, status))
    return local.Queued(run, '/nonexistent/' + name, 'tla_train', {})


class LocalQueue(unittest.TestCase):
    def setUp(self):
        self.saved = (local.RunProcess, local.REPORT_SECONDS, local.time)
        # a progress line at every poll, and no waiting between polls
        local.RunProcess, local.REPORT_SECONDS = StandIn, 0.0
        local.time = SimpleNamespace(time=time.time, sleep=lambda seconds: None)
        StandIn.started = []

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


if __name__ == '__main__':
    unittest.main()
