#!/usr/bin/env python3
"""`campaign describe` (scripts/tla_campaign/describe.py) on a made-up run directory: the final and
best evaluations, the first step past a return, the evaluations whose episodes the env ended
early (counted from episodes.csv's terminal flag, not read off the mean length), the processes
from the history, and a clear error for a directory that is not a run's. No ROS master needed."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts'))
from tla_campaign import describe, run_dir as rd  # noqa: E402

PROGRESS_COLUMNS = 'total_steps,return_mean,return_std,length,decisions,slow_steps,fast_steps'
EPISODE_COLUMNS = 'episode,evaluation,total_steps,return,length,fast_steps,terminal,truncated'
# (step, return mean, return std, mean length, episodes that ended early) of each evaluation
EVALUATIONS = [(0, 10.0, 1.0, 20.0, 2), (100, 500.0, 20.0, 100.0, 0), (200, 450.0, 300.0, 60.0, 1),
               (300, 700.0, 5.0, 100.0, 0)]


class DescribeTest(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='campaign_describe_test_')
        self.run = os.path.join(self.root, 'Hopper-v2', 'tla', 'seed1')
        os.makedirs(self.run)
        self.write('config.yaml', 'env: Hopper-v2\nalgo: tla\nseed: 1\nsteps: 300\neval_episodes: 2\n')
        progress = [PROGRESS_COLUMNS] + ['%d,%g,%g,%g,40,10,30' % e[:4] for e in EVALUATIONS]
        self.write('progress.csv', '\n'.join(progress) + '\n')
        episodes, number = [EPISODE_COLUMNS], 0
        for step, _, _, _, early in EVALUATIONS:
            # a training episode ended by the env, 7 steps (2 of them fast) returning step / 10
            episodes.append('%d,0,%d,%g,7,2,1,0' % (number, step, step / 10))
            for i in range(2):
                number += 1
                episodes.append('%d,1,%d,1.0,50,0,%d,%d' % (number, step, i < early, i >= early))
        self.write('episodes.csv', '\n'.join(episodes) + '\n')
        history = rd.History(self.run, 'abc123', 'local')
        history.end(0)

    def tearDown(self):
        shutil.rmtree(self.root)

    def write(self, name, text):
        with open(os.path.join(self.run, name), 'w') as f:
            f.write(text)

    def text(self, **kwargs):
        return '\n'.join(describe.describe(self.run, **kwargs))

    def test_a_run_still_going_gives_its_last_evaluation(self):
        text = self.text()
        self.assertIn('Hopper-v2 tla seed 1, 300 steps, at step 300', text)
        self.assertIn('last evaluation (step 300): 700.00 ± 5.00, 100.0 steps and 40.0 decisions (30.0 fast steps) '
                      'per episode, 0 of 2 episodes ended early', text)

    def test_a_reader_that_goes_away_ends_it_quietly(self):
        """`campaign describe RUN | head`: a pipe closed before it writes ends it with 141, no traceback."""
        script = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts', 'campaign')
        read_end, write_end = os.pipe()
        os.close(read_end)  # closed before the first write, so every write fails
        try:
            done = subprocess.run([sys.executable, script, 'describe', self.run], stdout=write_end,
                                  stderr=subprocess.PIPE, text=True, timeout=60)
        finally:
            os.close(write_end)
        self.assertEqual(done.returncode, 141, done.stderr)
        self.assertEqual(done.stderr, '')

    def test_a_finished_run(self):
        self.write('final_evaluation.txt', 'final\n')
        self.assertIn('finished\nfinal evaluation (step 300)', self.text())

    def test_best_and_first_passes(self):
        text = self.text(passes=[400.0, 600.0, 800.0])
        self.assertIn('best evaluation: 700.00 ± 5.00 at step 300', text)
        self.assertIn('first passes 400: at step 100', text)
        self.assertIn('first passes 600: at step 300', text)
        self.assertIn('first passes 800: never', text)

    def test_early_ends_are_counted_from_the_terminal_flag_of_evaluation_episodes(self):
        self.assertIn('evaluations from step 0 with an episode that ended early: 2 of 4 (20.0-60.0 steps per '
                      'episode, std up to 300.00)', self.text())
        self.assertIn('evaluations from step 100 with an episode that ended early: 1 of 3 (60.0-60.0',
                      self.text(early_from=100))
        self.assertIn('from step 300 with an episode that ended early: 0 of 1\n', self.text(early_from=300))

    def test_the_curve_falls_on_evaluations_by_default(self):
        # 300 steps, evaluations every 100 (a tenth of the run, 30, is no evaluation's step)
        self.write('config.yaml', 'env: Hopper-v2\nalgo: tla\nseed: 1\nsteps: 300\neval_episodes: 2\n'
                                  'eval_frequency: 100\n')
        self.assertIn('curve: 0: 10.00, 100: 500.00, 200: 450.00, 300: 700.00\n', self.text())

    def test_the_curve_and_the_processes(self):
        text = self.text(every=200)
        self.assertIn('curve: 0: 10.00, 200: 450.00\n', text)
        self.assertIn('processes: 1,', text)
        self.assertIn('from step 0: 0.00 h, exit 0, commit abc123', text)

    def test_training_episodes_between_the_curves_steps(self):
        text = self.text(every=200)
        self.assertIn("training episodes between the curve's steps:\n"
                      '  0-200: 2 episodes, 7.0 steps each, 2.14 return a step, fast layer on 28.6 % of steps\n'
                      '  200-300: 1 episodes, 7.0 steps each, 4.29 return a step, fast layer on 28.6 % of steps\n',
                      text)
        self.write('config.yaml', 'env: Hopper-v2\nalgo: td3\nseed: 1\nsteps: 300\neval_episodes: 2\n')
        self.assertIn('  0-200: 2 episodes, 7.0 steps each, 2.14 return a step\n', self.text(every=200))

    def test_a_directory_without_a_run_is_a_clear_error(self):
        os.remove(os.path.join(self.run, 'episodes.csv'))
        with self.assertRaisesRegex(describe.RunDescriptionError, 'no episodes.csv'):
            describe.describe(self.run)
        self.assertEqual(describe.main([self.run, os.path.join(self.root, 'nothing')]), 1)


if __name__ == '__main__':
    unittest.main()
