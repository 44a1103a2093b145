#!/usr/bin/env python3
"""A campaign's snapshot of its binaries (scripts/tla_campaign/run_dir.py): campaigns started at
the same moment snapshot into the same directory, and neither disturbs the other's copy. No ROS
master needed."""
import multiprocessing
import os
import shutil
import stat
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts'))
from tla_campaign import run_dir  # noqa: E402


def snapshot_many(source, bin_dir, times):
    for _ in range(times):
        run_dir.snapshot_binaries(source, bin_dir)


class SnapshotBinaries(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='campaign_run_dir_test_')
        self.source = os.path.join(self.root, 'tla_train')
        with open(self.source, 'wb') as f:
            f.write(b'#!/bin/sh\necho snapshot\n' + b'#' * 1_000_000)  # long enough that copies overlap
        os.chmod(self.source, 0o755)
        self.bin_dir = os.path.join(self.root, 'bin')

    def tearDown(self):
        shutil.rmtree(self.root)

    def test_copy_is_executable_and_equal(self):
        copy, env = run_dir.snapshot_binaries(self.source, self.bin_dir)
        self.assertEqual(copy, os.path.join(self.bin_dir, 'tla_train'))
        with open(copy, 'rb') as a, open(self.source, 'rb') as b:
            self.assertEqual(a.read(), b.read())
        self.assertTrue(os.stat(copy).st_mode & stat.S_IXUSR)
        self.assertTrue(env['LD_LIBRARY_PATH'].startswith(self.bin_dir))
        self.assertEqual(os.listdir(self.bin_dir), ['tla_train'], 'a temporary left behind')

    def test_another_campaigns_copy_in_progress_is_left_alone(self):
        # What another campaign's snapshot has half-written: this one must copy beside it, not
        # through it.
        run_dir.snapshot_binaries(self.source, self.bin_dir)
        names_before = set(os.listdir(self.bin_dir))
        for name in ('tla_train.new', '.tla_train.in_progress'):
            with open(os.path.join(self.bin_dir, name), 'w') as f:
                f.write('half a copy')
        run_dir.snapshot_binaries(self.source, self.bin_dir)
        self.assertEqual(set(os.listdir(self.bin_dir)) - names_before, {'tla_train.new', '.tla_train.in_progress'})
        for name in ('tla_train.new', '.tla_train.in_progress'):
            with open(os.path.join(self.bin_dir, name)) as f:
                self.assertEqual(f.read(), 'half a copy')

    def test_two_campaigns_at_once(self):
        workers = [multiprocessing.Process(target=snapshot_many, args=(self.source, self.bin_dir, 30))
                   for _ in range(2)]
        for w in workers:
            w.start()
        for w in workers:
            w.join(120)
        self.assertEqual([w.exitcode for w in workers], [0, 0])
        self.assertEqual(os.listdir(self.bin_dir), ['tla_train'])


if __name__ == '__main__':
    unittest.main()
