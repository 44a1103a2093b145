#!/usr/bin/env python3
"""scripts/plot_run on a tiny synthetic run directory (progress.csv, config.yaml and a bag written
here with tla_msgs messages): the PNGs are written, the default episode is the last evaluation
episode, and an episode that is not in the bag ends with exit status 2. No ROS master needed."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import rosbag
import rospy
from tla_msgs.msg import Action, EpisodeStats, GateState

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts', 'plot_run')
PNG_MAGIC = b'\x89PNG\r\n\x1a\n'
SLOW_PERIOD = 3
LENGTH = 12


def write_run(run_dir, seed=0, returns=(-1400.0, -600.0, -250.0)):
    os.makedirs(run_dir)
    with open(os.path.join(run_dir, 'config.yaml'), 'w') as f:
        f.write('algo: tla\nenv: Pendulum-v1\nhidden: [32, 32]\nseed: %d\nslow_period: %d\n' % (seed, SLOW_PERIOD))
    # the columns in another order than the trainer's, plus one it does not write (yet): plot_run
    # must read them by name
    with open(os.path.join(run_dir, 'progress.csv'), 'w') as f:
        f.write('wall_seconds,total_steps,future_column,decisions,return_std,return_mean,length,fast_steps\n')
        for i, ret in enumerate(returns):
            f.write('%.2f,%d,7,%.1f,%.3f,%.3f,12.000,%.1f\n' % (i * 10.0, i * 500, 12 - 2 * i, 50.0 + i, ret, 8 - 2 * i))


def write_bag(path):
    """Episodes 1 (training), 2 (evaluation) and 3 (training, cut short): the last evaluation
    episode, 2, is not the last episode of the bag."""
    with rosbag.Bag(path, 'w') as bag:
        t = 0
        for episode, evaluation, length in ((1, False, LENGTH), (2, True, LENGTH), (3, False, 4)):
            fast_steps = 0
            for step in range(length):
                t += 1
                stamp = rospy.Time(100, t * 1000)
                window_start = step % SLOW_PERIOD == 0
                fast = (step // SLOW_PERIOD) % 2 == 1
                fast_steps += fast
                bag.write('/tla/gate', GateState(episode=episode, step=step, fast_active=fast,
                                                 window_start=window_start), stamp)
                bag.write('/tla/action', Action(episode=episode, step=step, action=[0.1 * step - 0.5, 1.0],
                                                source=1 if fast else 0, window_start=window_start,
                                                decision=window_start or fast), stamp)
            bag.write('/tla/episode', EpisodeStats(episode=episode, evaluation=evaluation, total_steps=500,
                                                   episode_return=-123.0, length=length,
                                                   decisions=length // SLOW_PERIOD + fast_steps,
                                                   slow_steps=(length + SLOW_PERIOD - 1) // SLOW_PERIOD,
                                                   fast_steps=fast_steps, truncated=True),
                      rospy.Time(100, t * 1000 + 1))


def plot_run(*args):
    return subprocess.run([sys.executable, SCRIPT] + list(args), capture_output=True, text=True, timeout=120)


class PlotRun(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix='plot_run_test_')
        self.run_dir = os.path.join(self.tmp, 'run')
        write_run(self.run_dir)
        write_bag(os.path.join(self.run_dir, 'episodes.bag'))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def assertPng(self, path):
        self.assertTrue(os.path.isfile(path), path + ' was not written')
        with open(path, 'rb') as f:
            self.assertEqual(f.read(8), PNG_MAGIC, path + ' is not a PNG')
        self.assertGreater(os.path.getsize(path), 1000, path + ' is suspiciously small')

    def test_writes_both_figures_of_the_last_evaluation_episode(self):
        out = plot_run(self.run_dir)
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        self.assertPng(os.path.join(self.run_dir, 'learning_curves.png'))
        self.assertPng(os.path.join(self.run_dir, 'gate_timeline.png'))
        self.assertIn('episode 2, evaluation', out.stdout)

    def test_episode_option_and_out_dir(self):
        out_dir = os.path.join(self.tmp, 'plots')
        out = plot_run(self.run_dir, '--episode', '3', '--out', out_dir)
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        self.assertPng(os.path.join(out_dir, 'learning_curves.png'))
        self.assertPng(os.path.join(out_dir, 'gate_timeline.png'))
        self.assertIn('episode 3, training', out.stdout)
        self.assertFalse(os.path.exists(os.path.join(self.run_dir, 'gate_timeline.png')))

    def test_missing_episode_exits_2_and_lists_the_episodes(self):
        out = plot_run(self.run_dir, '--episode', '99')
        self.assertEqual(out.returncode, 2, out.stdout + out.stderr)
        self.assertIn('episode 99 is not in', out.stderr)
        self.assertIn('1, 2, 3', out.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.run_dir, 'gate_timeline.png')))

    def test_without_a_bag_only_the_learning_curves(self):
        os.remove(os.path.join(self.run_dir, 'episodes.bag'))
        out = plot_run(self.run_dir)
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        self.assertPng(os.path.join(self.run_dir, 'learning_curves.png'))
        self.assertFalse(os.path.exists(os.path.join(self.run_dir, 'gate_timeline.png')))
        self.assertEqual(len([line for line in out.stdout.splitlines() if 'no bag' in line]), 1, out.stdout)

    def test_missing_progress_names_the_file(self):
        os.remove(os.path.join(self.run_dir, 'progress.csv'))
        out = plot_run(self.run_dir)
        self.assertEqual(out.returncode, 1, out.stdout + out.stderr)
        self.assertIn(os.path.join(self.run_dir, 'progress.csv'), out.stderr)

    def test_compare_several_seeds(self):
        second = os.path.join(self.tmp, 'run_seed1')
        write_run(second, seed=1, returns=(-1300.0, -500.0, -200.0))
        figure = os.path.join(self.tmp, 'docs', 'compare.png')
        out = plot_run(self.run_dir, second, '--compare', figure)
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        self.assertPng(figure)
        self.assertFalse(os.path.exists(os.path.join(second, 'learning_curves.png')))

    def test_help(self):
        out = plot_run('--help')
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn('--compare', out.stdout)


if __name__ == '__main__':
    unittest.main()
