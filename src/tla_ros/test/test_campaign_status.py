#!/usr/bin/env python3
"""campaign status (scripts/tla_campaign/status.py) on run directories made by hand: a finished
run (in its run directory or only in the results), one running (its history row or its log kept
up to date, the current process's last progress line read, "ETA -" and "last eval -" included),
one whose campaign was killed (a stale running row: stopped, at its checkpoint), one stopped by a
signal, one that failed, one not started, one whose history cannot be read, one whose lock a
process here holds (running, however old its files); and the command over a spec, touching
nothing, and over several specs with --only. No ROS master and no tla_train needed."""
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts'))
from tla_campaign import run_dir as rd, status  # noqa: E402

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts', 'campaign')
SPEC = 'name: watch\ngroups:\n  - envs: [Pendulum-v1]\n    algos: [tla]\n    seeds: 5\n'


class Status(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='tla_status_test_')
        self.runs, self.results = os.path.join(self.root, 'runs'), os.path.join(self.root, 'results')

    def tearDown(self):
        shutil.rmtree(self.root, ignore_errors=True)

    def run_dir(self, seed, history_status=None, log='', checkpoint=None, finished=False, where=None):
        path = os.path.join(where or self.runs, 'Pendulum-v1', 'tla', 'seed%d' % seed)
        os.makedirs(path)
        with open(os.path.join(path, 'config.yaml'), 'w') as f:
            f.write('steps: 30000\n')
        with open(os.path.join(path, 'campaign.log'), 'w') as f:
            f.write(log)
        if history_status:
            with open(os.path.join(path, rd.HISTORY), 'w', newline='') as f:
                writer = csv.DictWriter(f, rd.HISTORY_COLUMNS)
                writer.writeheader()
                writer.writerow(dict({c: '' for c in rd.HISTORY_COLUMNS}, started_utc='2026-01-01T00:00:00Z',
                                     seconds='60.0', exit_status=history_status, from_step='0'))
        if checkpoint:
            os.makedirs(os.path.join(path, 'resume', 'step_%d' % checkpoint))
            open(os.path.join(path, 'resume', 'step_%d' % checkpoint, 'MANIFEST'), 'w').close()
        if finished:
            with open(os.path.join(path, 'progress.csv'), 'w') as f:
                f.write('total_steps,return_mean\n30000,-160.23\n')
            open(os.path.join(path, 'final_evaluation.txt'), 'w').close()
        return path

    def test_each_state_of_a_run(self):
        log = ('step 5000/30000  120.0 steps/s  last eval -900.12  ETA 208 s  (...)\n'
               'step 12000/30000  118.5 steps/s  last eval -412.50  ETA 152 s  (...)\n')
        running = self.run_dir(0, rd.RUNNING, log)
        killed = self.run_dir(1, rd.RUNNING, log, checkpoint=10000)
        old = time.time() - 10 * status.STALE_SECONDS
        for name in (rd.HISTORY, 'campaign.log'):
            os.utime(os.path.join(killed, name), (old, old))
        stopped = self.run_dir(2, '-15', log, checkpoint=10000)
        finished = self.run_dir(3, '0', finished=True)
        in_results = self.run_dir(4, '0', finished=True, where=self.results)

        def results(path):
            return os.path.join(self.results, os.path.relpath(path, self.runs))
        self.assertEqual(status.run_status(running, results(running)),
                         ('running', 'running: step 12,000 of 30,000 (40 %), 118.5 steps/s, last evaluation -412.50, '
                                     '3 min left'))
        self.assertEqual(status.run_status(killed, results(killed)),
                         ('stopped', 'stopped (its campaign was killed): goes on from step 10,000 of 30,000'))
        self.assertEqual(status.run_status(stopped, results(stopped)),
                         ('stopped', 'stopped (its process was stopped by signal 15): goes on from step 10,000 of '
                                     '30,000'))
        failed = self.run_dir(5, '3', log)
        self.assertEqual(status.run_status(failed, results(failed)),
                         ('stopped', 'stopped (its last process failed with exit status 3): goes on from step 0 of '
                                     '30,000'))
        # its history row not brought up to date for a while (its campaign busy), its log is
        os.utime(os.path.join(running, rd.HISTORY), (old, old))
        self.assertEqual(status.run_status(running, results(running))[0], 'running')
        os.utime(os.path.join(running, 'campaign.log'), (old, old))
        self.assertEqual(status.run_status(running, results(running))[0], 'stopped')
        # a resumed process that has logged nothing yet is not shown the last one's steps; then its
        # first line, before any evaluation and with no step made lately
        with open(os.path.join(running, 'campaign.log'), 'a') as f:
            f.write('$ tla_train --resume %s\n# commit abc, from step 10000\n' % running)
        self.assertEqual(status.run_status(running, results(running)), ('running', 'running, no step logged yet'))
        with open(os.path.join(running, 'campaign.log'), 'a') as f:
            f.write('step 10000/30000  0.0 steps/s  last eval -  ETA -  (...)\n')
        self.assertEqual(status.run_status(running, results(running)),
                         ('running', 'running: step 10,000 of 30,000 (33 %), 0.0 steps/s, last evaluation none yet, '
                                     'no step made lately'))
        with open(os.path.join(failed, rd.HISTORY), 'w') as f:
            f.write('started_utc,seconds\n2026-01-01T00:00:00Z,60.0\n')
        self.assertEqual(status.run_status(failed, results(failed))[0], 'stopped')
        os.remove(os.path.join(failed, rd.HISTORY))
        os.mkdir(os.path.join(failed, rd.HISTORY))  # a history that cannot be read at all
        self.assertEqual(status.run_status(failed, results(failed))[0], 'unknown')
        self.assertEqual(status.run_status(finished, results(finished)), ('finished', 'finished, final return -160.23'))
        self.assertEqual(status.run_status(os.path.join(self.runs, 'none'), in_results),
                         ('finished', 'finished, final return -160.23'))
        self.assertEqual(status.run_status(os.path.join(self.runs, 'none'), os.path.join(self.results, 'none')),
                         ('waiting', 'not started'))

    def test_a_run_whose_lock_is_held_here_is_running_however_old_its_files(self):
        log = 'step 360000/1000000  40.2 steps/s  last eval 635.61  ETA 15920 s  (...)\n'
        path = self.run_dir(0, rd.RUNNING, log)
        old = time.time() - 10 * status.STALE_SECONDS
        for name in (rd.HISTORY, 'campaign.log'):
            os.utime(os.path.join(path, name), (old, old))
        lock = rd.take_lock(path)
        try:
            self.assertTrue(rd.locked_here(path))
            self.assertEqual(status.run_status(path, os.path.join(self.results, 'x')),
                             ('running', 'running: step 360,000 of 1,000,000 (36 %), 40.2 steps/s, last evaluation '
                                         '635.61, 4.4 h left'))
        finally:
            os.close(lock)
        self.assertFalse(rd.locked_here(path))
        self.assertEqual(status.run_status(path, os.path.join(self.results, 'x'))[0], 'stopped')

    def test_a_history_that_is_not_text_or_has_no_status_is_told(self):
        path = self.run_dir(0, '')
        self.assertEqual(status.run_status(path, os.path.join(self.results, 'x')),
                         ('stopped', 'stopped: goes on from step 0 of 30,000'))
        with open(os.path.join(path, rd.HISTORY), 'wb') as f:
            f.write(b'started_utc,seconds\n\xff\xfe\x00,1\n')
        state, text = status.run_status(path, os.path.join(self.results, 'x'))
        self.assertEqual(state, 'unknown')
        self.assertIn('its history cannot be read', text)

    def test_the_command_counts_a_specs_runs_and_touches_nothing(self):
        spec = os.path.join(self.root, 'watch.yaml')
        with open(spec, 'w') as f:
            f.write(SPEC)
        self.run_dir(0, rd.RUNNING, 'step 100/30000  10.0 steps/s  last eval -1200.00  ETA 2990 s\n')
        self.run_dir(1, '-15', checkpoint=5000)
        self.run_dir(2, '0', finished=True)
        before = self.files()
        done = subprocess.run([sys.executable, SCRIPT, 'status', spec, '--runs-dir', self.runs, '--results-dir',
                               self.results], capture_output=True, text=True, timeout=60)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        self.assertIn('watch: 5 runs: 1 finished, 1 running, 1 stopped, 2 not started', done.stdout)
        self.assertIn('  Pendulum-v1/tla/seed3: not started', done.stdout)
        self.assertEqual(before, self.files(), 'status wrote or locked something')

    def test_the_command_over_several_specs_and_only_some_runs(self):
        specs = []
        for name in ('watch', 'other'):
            specs.append(os.path.join(self.root, name + '.yaml'))
            with open(specs[-1], 'w') as f:
                f.write(SPEC.replace('watch', name).replace('Pendulum-v1', 'Pendulum-v1' if name == 'watch'
                                                                         else 'MountainCarContinuous-v0'))
        runs = os.path.join(self.runs, 'watch')
        self.run_dir(0, '-15', checkpoint=5000, where=runs)
        unreadable = self.run_dir(1, '0', where=runs)
        os.remove(os.path.join(unreadable, rd.HISTORY))
        os.mkdir(os.path.join(unreadable, rd.HISTORY))
        done = subprocess.run([sys.executable, SCRIPT, 'status'] + specs + [
            '--runs-dir', self.runs, '--results-dir', self.results, '--only', 'Pendulum-v1/tla/seed[01]'],
            capture_output=True, text=True, timeout=60)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        self.assertIn('watch: 2 runs: 0 finished, 0 running, 1 stopped, 0 not started, 1 unknown (run directories in '
                      '%s)' % runs, done.stdout)
        self.assertNotIn('other', done.stdout, '--only left the spec no run: it is not listed')
        self.assertNotIn('seed2', done.stdout)
        self.assertIn('Pendulum-v1/tla/seed0: stopped (its process was stopped by signal 15): goes on from step '
                      '5,000', done.stdout)

    def files(self):
        """Every file and directory below the root, with its size and modification time."""
        found = []
        for directory, subdirectories, names in os.walk(self.root):
            for name in names + subdirectories:
                info = os.stat(os.path.join(directory, name))
                found.append((os.path.join(directory, name), info.st_size, info.st_mtime_ns))
        return sorted(found)


if __name__ == '__main__':
    unittest.main()
