#!/usr/bin/env python3
"""The asynchronous mode through train.launch: the sim steps on the wall clock, every training
step reaches the learner, which keeps to its update-to-data cap and reports its ratio, policy lag
and deadline misses on /tla/learner/status; two actor groups feed one learner; and a clock too
fast for the graph misses deadlines, holds actions and still ends with nothing dropped; a
learner killed mid-run is restarted and goes on from its checkpoint with the sims where they are;
and one killed after the training runs the final evaluation itself."""
import csv
import os
import re
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

from launch_process import finish, free_port, plain

ASYNC_LINE = re.compile(r'async: (\d+) updates, ([0-9.]+) per step \(limit ([0-9.]+)\); policy lag (.*); '
                        r'(\d+) deadline misses, (\d+) transitions dropped')
SMALL = 'start_steps=300 eval_frequency=750 eval_episodes=2 hidden=[16,16] batch_size=16'


class AsyncMode(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='tla_async_')
        self.run_dir = os.path.join(self.root, 'run')

    def tearDown(self):
        shutil.rmtree(self.root, ignore_errors=True)

    def launch(self, *args, watch_status=False):
        port = free_port()
        env = dict(os.environ, ROS_LOG_DIR=os.path.join(self.root, 'log'), ROS_MASTER_URI='http://localhost:%d' % port)
        proc = subprocess.Popen(['roslaunch', '-p', str(port), 'tla_ros', 'train.launch', 'steps:=1500',
                                 'run_dir:=' + self.run_dir, 'mode:=async', 'overrides:=' + SMALL] + list(args),
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                                start_new_session=True)
        status = ''
        if watch_status:
            # What a user sees with rostopic echo: an asynchronous status with updates done.
            deadline = time.time() + 120
            while time.time() < deadline and proc.poll() is None:
                echo = subprocess.run(['rostopic', 'echo', '-n', '1', '/tla/learner/status'], env=env, text=True,
                                      stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, timeout=60)
                if re.search(r'^updates: [1-9]', echo.stdout, re.M):
                    status = echo.stdout
                    break
                time.sleep(0.5)
        code, out = finish(proc, 240)
        if code is None:
            self.fail('the launch did not end:\n' + out[-4000:])
        lines = [line.strip() for line in out.splitlines()]
        return code, '\n'.join(line for line in lines if line), status

    def check_run(self, code, text):
        self.assertEqual(code, 0, text[-3000:])
        self.assertTrue(os.path.exists(os.path.join(self.run_dir, 'final_evaluation.txt')), text[-3000:])
        found = ASYNC_LINE.search(text)
        self.assertIsNotNone(found, text[-3000:])
        updates, ratio, limit, _, misses, dropped = found.groups()
        # Every training step stored, and no more updates than the cap allows after start_steps.
        self.assertEqual(int(dropped), 0, text[-3000:])
        self.assertLessEqual(int(updates), 1500 - 300)
        self.assertGreater(int(updates), 0)
        self.assertLessEqual(float(ratio), float(limit))
        self.assertIn('1500 training steps in', text)
        return int(misses)

    def episodes(self):
        with open(os.path.join(self.run_dir, 'episodes.csv')) as f:
            return list(csv.DictReader(f))

    def test_one_group_runs_on_the_clock_and_reports_its_ratio_and_lag(self):
        code, text, status = self.launch('time_scale:=20', watch_status=True)
        self.check_run(code, text)
        self.assertRegex(text, r'sim: async: a step every 2\.50 ms of wall time \(20\.0 Hz of env time x 20\.00\)')
        self.assertRegex(status, r'(?m)^asynchronous: True$', status)
        ratio = float(re.search(r'(?m)^update_to_data: ([0-9.e-]+)$', status).group(1))
        self.assertGreater(ratio, 0.0, status)
        self.assertLessEqual(ratio, 1.0, status)
        self.assertRegex(status, r'(?m)^policy_lag_histogram: "?mean [0-9.]+, max \d+ \(0: \d+', status)
        self.assertRegex(status, r'(?m)^deadline_misses: \d+$', status)
        self.assertRegex(status, r'(?m)^dropped: 0$', status)

    def test_two_actor_groups_feed_one_learner(self):
        code, text, _ = self.launch('time_scale:=20', 'actors:=2', 'nodelet:=false')
        self.check_run(code, text)
        rows = self.episodes()
        training = [int(r['episode']) for r in rows if r['evaluation'] == '0']
        evaluation = [int(r['episode']) for r in rows if r['evaluation'] == '1']
        # Group g's episodes are g, g + 2, ...: both groups trained, and only group 0 evaluated.
        self.assertTrue(any(e % 2 == 0 for e in training), training)
        self.assertTrue(any(e % 2 == 1 for e in training), training)
        self.assertTrue(evaluation and all(e % 2 == 0 for e in evaluation), evaluation)
        self.assertEqual(len(set(int(r['episode']) for r in rows)), len(rows))

    def test_a_clock_too_fast_for_the_graph_holds_actions_and_drops_nothing(self):
        # 20 Hz x 2000: a step every 25 us, faster than the graph's round trip.
        code, text, _ = self.launch('time_scale:=2000')
        misses = self.check_run(code, text)
        sim_misses = int(re.search(r'sim: (\d+) deadline misses', text).group(1))
        self.assertGreater(misses, 0, text[-3000:])
        # The learner counts those of the episodes that ended; the sim, every one.
        self.assertLessEqual(misses, sim_misses)
        # check_run found nothing dropped: the switch ended each held step in order, or the
        # learner's sequence check would have dropped the rest of its episode.

    def launch_and_kill_the_learner(self, steps, overrides, at_checkpoint):
        """respawn_async (docs/async.md): one process per node, so that roslaunch restarts the
        learner alone; it is killed with SIGKILL once the checkpoint at at_checkpoint is written.
        Returns whether it was killed, the launch's exit code and its log."""
        port = free_port()
        env = dict(os.environ, ROS_LOG_DIR=os.path.join(self.root, 'log'), ROS_MASTER_URI='http://localhost:%d' % port)
        log_path = os.path.join(self.root, 'launch.log')
        with open(log_path, 'w') as log:
            proc = subprocess.Popen(['roslaunch', '-p', str(port), 'tla_ros', 'train.launch', 'steps:=%d' % steps,
                                     'run_dir:=' + self.run_dir, 'mode:=async', 'time_scale:=5', 'nodelet:=false',
                                     'overrides:=' + overrides],
                                    stdout=log, stderr=subprocess.STDOUT, text=True, env=env, start_new_session=True)
            manifest = os.path.join(self.run_dir, 'resume', 'step_%d' % at_checkpoint, 'MANIFEST')
            deadline = time.time() + 120
            while not os.path.exists(manifest) and proc.poll() is None and time.time() < deadline:
                time.sleep(0.05)
            killed = os.path.exists(manifest)
            if killed:
                info = subprocess.run(['rosnode', 'info', '/tla/learner'], env=env, text=True, timeout=60,
                                      stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
                os.kill(int(re.search(r'Pid: (\d+)', info.stdout).group(1)), signal.SIGKILL)
            code, _ = finish(proc, 240)
        with open(log_path) as f:
            text = plain(f.read())
        self.assertTrue(killed, 'no checkpoint at %d steps:\n' % at_checkpoint + text[-3000:])
        self.assertIsNotNone(code, 'the launch did not end:\n' + text[-4000:])
        self.assertEqual(code, 0, text[-3000:])
        self.assertTrue(os.path.exists(os.path.join(self.run_dir, 'final_evaluation.txt')), text[-3000:])
        return text

    def evaluated_steps(self):
        with open(os.path.join(self.run_dir, 'progress.csv')) as f:
            return [int(row['total_steps']) for row in csv.DictReader(f)]

    def test_a_killed_learner_comes_back_and_the_run_finishes(self):
        # On a clock slow enough (100 Hz) that the restart falls well inside the run.
        overrides = 'start_steps=300 eval_frequency=1000 eval_episodes=2 hidden=[16,16] batch_size=16 checkpoint_every=500'
        text = self.launch_and_kill_the_learner(4000, overrides, 500)
        self.assertRegex(text, r'learner: the learner goes on from .*step_\d+/state\.bin \(\d+ training steps, '
                               r'\d+ evaluations\); the sims go on where they are')
        found = ASYNC_LINE.search(text)
        self.assertIsNotNone(found, text[-3000:])
        # Dropped: the rest of the episode the sim was in when the learner came back, no more.
        self.assertLess(int(found.group(6)), 200, found.group(0))
        evaluated = self.evaluated_steps()
        # One evaluation may have ended while no learner listened; the others are there once each.
        self.assertEqual(evaluated, sorted(set(evaluated)))
        self.assertEqual(evaluated[0], 0)
        self.assertEqual(evaluated[-1], 4000)
        # The restarted learner went on taking checkpoints (before the end's, at 4000).
        steps = [int(name[len('step_'):]) for name in os.listdir(os.path.join(self.run_dir, 'resume'))
                 if name.startswith('step_')]
        self.assertTrue(any(500 < step < 4000 for step in steps), steps)

    def test_a_learner_killed_after_the_training_runs_the_final_evaluation_itself(self):
        # Killed at the training's end, as the sims begin the final evaluation (8 episodes of 200
        # steps, 16 s at 100 Hz): what they send of it is lost, and the run still completes.
        text = self.launch_and_kill_the_learner(1500, SMALL + ' eval_episodes=8 checkpoint_every=500', 1500)
        self.assertRegex(text, r'learner: the learner goes on from .*step_1500/state\.bin')
        self.assertIn('the training had ended: the learner evaluates its final weights in process (8 episodes)', text)
        evaluated = self.evaluated_steps()
        self.assertEqual(evaluated, sorted(set(evaluated)))
        self.assertEqual(evaluated[-1], 1500)

    def test_a_bad_mode_is_rejected_by_name(self):
        done = subprocess.run(['roslaunch', '-p', str(free_port()), 'tla_ros', 'train.launch', 'mode:=fast',
                               'run_dir:=' + self.run_dir],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=120,
                              env=dict(os.environ, ROS_LOG_DIR=os.path.join(self.root, 'log')))
        self.assertIn('mode: expected sync or async', done.stdout)


if __name__ == '__main__':
    unittest.main()
