#!/usr/bin/env python3
"""What a campaign writes in a run directory and the results tree (scripts/tla_campaign/run_dir.py):
campaigns started at the same moment snapshot their binaries into one directory and write one
run's history, and neither disturbs the other's file; a rebuild does not change a running
campaign's binaries; a copy of a run's results cut short does
not leave them looking finished; a history row left running by a killed campaign is settled. No ROS master needed."""
import multiprocessing
import os
import shutil
import stat
import sys
import tempfile
import unittest
from unittest import mock

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts'))
from tla_campaign import run_dir  # noqa: E402


def snapshot_many(source, bin_dir, times):
    for _ in range(times):
        run_dir.snapshot_binaries(source, bin_dir)


def write_history_many(directory, times):
    history = run_dir.History(directory, 'abc123', 'local')
    for _ in range(times):
        history.update()


class SnapshotBinaries(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='campaign_run_dir_test_')
        self.source = os.path.join(self.root, 'tla_train')
        self.write_source(b'first build')
        self.bin_dir = os.path.join(self.root, 'bin')

    def tearDown(self):
        shutil.rmtree(self.root)

    def write_source(self, build):
        with open(self.source, 'wb') as f:
            f.write(b'#!/bin/sh\necho ' + build + b'\n' + b'#' * 1_000_000)  # long enough that copies overlap
        os.chmod(self.source, 0o755)

    def test_copy_is_executable_and_equal(self):
        copy, env = run_dir.snapshot_binaries(self.source, self.bin_dir)
        self.assertEqual(os.path.basename(copy), 'tla_train')
        with open(copy, 'rb') as a, open(self.source, 'rb') as b:
            self.assertEqual(a.read(), b.read())
        self.assertTrue(os.stat(copy).st_mode & stat.S_IXUSR)
        self.assertTrue(env['LD_LIBRARY_PATH'].startswith(os.path.dirname(copy) + ':')
                        or env['LD_LIBRARY_PATH'] == os.path.dirname(copy))
        self.assertEqual(os.listdir(self.bin_dir), [os.path.basename(os.path.dirname(copy))], 'a temporary left behind')

    def test_a_rebuild_leaves_the_snapshot_of_a_running_campaign_alone(self):
        first, _ = run_dir.snapshot_binaries(self.source, self.bin_dir)
        self.assertEqual(run_dir.snapshot_binaries(self.source, self.bin_dir)[0], first, 'the same build, one snapshot')
        self.write_source(b'second build')
        second, _ = run_dir.snapshot_binaries(self.source, self.bin_dir)
        self.assertNotEqual(second, first)
        with open(first, 'rb') as f:
            self.assertTrue(f.read().startswith(b'#!/bin/sh\necho first build'), 'the first campaign\'s binary changed')
        with open(second, 'rb') as f:
            self.assertTrue(f.read().startswith(b'#!/bin/sh\necho second build'))

    def test_two_campaigns_at_once(self):
        workers = [multiprocessing.Process(target=snapshot_many, args=(self.source, self.bin_dir, 30))
                   for _ in range(2)]
        for w in workers:
            w.start()
        for w in workers:
            w.join(120)
        self.assertEqual([w.exitcode for w in workers], [0, 0])
        self.assertEqual(len(os.listdir(self.bin_dir)), 1, os.listdir(self.bin_dir))


class HistoryTest(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='campaign_history_test_')

    def tearDown(self):
        shutil.rmtree(self.root)

    def test_two_writers_at_once(self):
        workers = [multiprocessing.Process(target=write_history_many, args=(self.root, 300)) for _ in range(2)]
        for w in workers:
            w.start()
        for w in workers:
            w.join(120)
        self.assertEqual([w.exitcode for w in workers], [0, 0])
        self.assertEqual(os.listdir(self.root), [run_dir.HISTORY], 'a temporary left behind')
        rows = run_dir.read_history(self.root)
        self.assertIn(len(rows), (1, 2))
        self.assertTrue(all(row['commit'] == 'abc123' for row in rows))


class CopyResults(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='campaign_copy_results_test_')
        self.run = os.path.join(self.root, 'run')
        self.results = os.path.join(self.root, 'results')
        os.makedirs(self.run)
        for name in run_dir.RESULT_FILES:
            with open(os.path.join(self.run, name), 'w') as f:
                f.write('new ' + name)

    def tearDown(self):
        shutil.rmtree(self.root)

    def test_copies_every_file(self):
        run_dir.copy_results(self.run, self.results)
        self.assertEqual(sorted(os.listdir(self.results)), sorted(run_dir.RESULT_FILES))
        self.assertTrue(run_dir.finished(self.results))

    def test_a_copy_cut_short_is_not_finished_and_keeps_the_old_files_whole(self):
        os.makedirs(self.results)
        with open(os.path.join(self.results, 'episodes.csv'), 'w') as f:
            f.write('old episodes.csv')
        real_copyfile = shutil.copyfile

        def killed_on_episodes(source, target):
            if source.endswith('episodes.csv'):
                real_copyfile(source, target)
                with open(target, 'w') as f:
                    f.write('half')
                raise KeyboardInterrupt  # the campaign stopped mid-copy
            return real_copyfile(source, target)
        with mock.patch.object(shutil, 'copyfile', killed_on_episodes):
            with self.assertRaises(KeyboardInterrupt):
                run_dir.copy_results(self.run, self.results)
        self.assertFalse(run_dir.finished(self.results), 'results missing files look finished')
        with open(os.path.join(self.results, 'episodes.csv')) as f:
            self.assertEqual(f.read(), 'old episodes.csv')
        self.assertNotIn('half', ''.join(open(os.path.join(self.results, n)).read()
                                         for n in os.listdir(self.results)))
        self.assertEqual(sorted(os.listdir(self.results)), ['config.yaml', 'episodes.csv', 'progress.csv'])


class PublishTest(unittest.TestCase):
    """A campaign killed after its run finished, before it wrote how the run's process ended, left
    the history's row running; the campaign that next finds the run finished settles it."""
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='campaign_publish_test_')
        self.run = os.path.join(self.root, 'run')
        self.results = os.path.join(self.root, 'results')
        os.makedirs(self.run)
        run_dir.History(self.run, 'abc123', 'local').update()  # the killed campaign's row
        with open(os.path.join(self.run, 'final_evaluation.txt'), 'w') as f:
            f.write('final')

    def tearDown(self):
        shutil.rmtree(self.root)

    def exit_statuses(self, directory):
        return [row['exit_status'] for row in run_dir.read_history(directory)]

    def test_a_running_row_left_by_a_killed_campaign_is_marked_killed(self):
        self.assertEqual(self.exit_statuses(self.run), [run_dir.RUNNING])
        run_dir.publish_unless_locked(self.run, self.results)
        self.assertEqual(self.exit_statuses(self.run), [run_dir.KILLED])
        self.assertEqual(self.exit_statuses(self.results), [run_dir.KILLED])
        self.assertTrue(run_dir.finished(self.results))

    def test_a_run_locked_by_the_campaign_finishing_it_is_left_to_that_campaign(self):
        lock = run_dir.take_lock(self.run)
        try:
            run_dir.publish_unless_locked(self.run, self.results)
        finally:
            os.close(lock)
        self.assertEqual(self.exit_statuses(self.run), [run_dir.RUNNING])
        self.assertFalse(os.path.exists(self.results))


if __name__ == '__main__':
    unittest.main()
