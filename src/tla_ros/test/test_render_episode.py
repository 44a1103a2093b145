#!/usr/bin/env python3
"""render_episode on a Hopper-v2 run: the episode it renders is the run's own evaluation episode
(the same return and length), the video has a frame per stride of steps, and the still shows
the overlay: the gate's timeline in the slow layer's colour along the bottom, text at the top."""
import os
import re
import shutil
import subprocess
import tempfile
import unittest

import matplotlib.image

SUMMARY = re.compile(r'episode 0: return (-?[0-9.]+) over (\d+) steps, (\d+) decisions')
WROTE = re.compile(r'wrote (\S+) \((\d+) frames, (\d+)x(\d+), ([0-9.]+) fps\)')
EVALUATION = re.compile(r'Hopper-v2 seed 0\s+1\s+(-?[0-9.]+)\s+\S+\s+\S+\s+\S+\s+\S+\s+\S+\s+\S+\s+([0-9.]+)')


class RenderEpisode(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = tempfile.mkdtemp(prefix='tla_render_')
        cls.run_dir = os.path.join(cls.root, 'run')
        subprocess.run(['rosrun', 'tla_core', 'tla_train', '--env', 'Hopper-v2', '--steps', '0', '--set', 'eval_episodes=1',
                        '--set', 'hidden=[16,16]', '--run-dir', cls.run_dir], check=True, stdout=subprocess.DEVNULL)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.root, ignore_errors=True)

    def render(self, *args):
        return subprocess.run(['rosrun', 'tla_ros', 'render_episode', self.run_dir] + list(args), text=True,
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT)

    def test_renders_the_runs_evaluation_episode_with_its_overlay(self):
        gif, still = os.path.join(self.root, 'episode.gif'), os.path.join(self.root, 'still.png')
        out = self.render('--out', gif, '--still', still, '--still-step', '2', '--width', '160', '--height', '120',
                          '--stride', '1')
        self.assertEqual(out.returncode, 0, out.stdout)
        summary, wrote = SUMMARY.search(out.stdout), WROTE.search(out.stdout)
        self.assertIsNotNone(summary, out.stdout)
        with open(os.path.join(self.run_dir, 'final_evaluation.txt')) as f:
            evaluation = EVALUATION.search(f.read())
        self.assertIsNotNone(evaluation)
        # The very episode the run evaluated: its return to the table's digits, its length.
        self.assertAlmostEqual(float(summary.group(1)), float(evaluation.group(1)), delta=0.006)
        self.assertEqual(int(summary.group(2)), round(float(evaluation.group(2))))
        self.assertEqual(int(wrote.group(2)), int(summary.group(2)))  # a frame per step at stride 1
        self.assertEqual((wrote.group(3), wrote.group(4)), ('160', '120'))
        self.assertGreater(os.path.getsize(gif), 1000)
        image = matplotlib.image.imread(still)
        self.assertEqual(image.shape[:2], (120, 160))
        bottom = image[-3, :, :3]
        layers = ([0.25, 0.5, 0.9], [1.0, 0.55, 0.1])  # slow, fast
        # The strip: the steps so far in their layer's colour at its left, the rest dark.
        self.assertTrue(any(all(abs(float(bottom[0][c]) - colour[c]) < 0.02 for c in range(3)) for colour in layers),
                        bottom[0])
        self.assertLess(float(bottom[-1].max()), 0.2)
        # The text box at the top left is drawn over the scene.
        self.assertGreater(float(image[:30, :60, :3].std()), 0.05)

    def test_a_still_past_the_episodes_end_is_its_last_frame(self):
        still = os.path.join(self.root, 'late.png')
        out = self.render('--out', os.path.join(self.root, 'late.mp4'), '--still', still, '--still-step', '100000',
                          '--width', '160', '--height', '120')
        self.assertEqual(out.returncode, 0, out.stdout)
        self.assertIn('(the episode ended first: its last frame, step ', out.stdout)
        self.assertEqual(matplotlib.image.imread(still).shape[:2], (120, 160))

    def test_refuses_an_unknown_format_and_a_missing_episode(self):
        out = self.render('--out', os.path.join(self.root, 'x.avi'))
        self.assertEqual(out.returncode, 1)
        self.assertIn('out: expected a .mp4, .gif or .png file', out.stdout)
        out = self.render('--episode', '-1')
        self.assertNotEqual(out.returncode, 0)


if __name__ == '__main__':
    unittest.main()
