#!/usr/bin/env python3
"""scripts/gate_values on a run directory and bag written here with tla_msgs messages: the realized
sum after each window start is the gate's target (window rewards less the energy and consistency
penalties, discounted once a window; nothing after a fall, and at the time limit what the last
window's Q implies for the final state), training episodes and episodes the bag ends inside are
left out, warm-up windows are skipped, and inputs it cannot read end with a message naming what is
wrong. No ROS master needed."""
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import rosbag
import rospy
from tla_msgs.msg import Action, EpisodeStats, GateState, Observation

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts', 'gate_values')

# (episode, evaluation, rewards of steps 1.., how it ends, {window start: (opened, [Q keep, Q open], slow action)});
# an episode ends with a fall, at the time limit, or not at all (the bag stops inside it)
EPISODES = (
    (1, True, [1.0, 2.0, 3.0, 4.0, 5.0], 'fell',
     {0: (False, [10.0, 4.0], [0.2, 0.2]), 2: (True, [1.0, 3.0], [1.0, -1.0]), 4: (True, [7.0, 2.0], [0.5, 0.5])}),
    (2, True, [1.0, 1.0, 1.0, 1.0, 1.0], 'time limit',
     {0: (True, [0.0, 8.0], [0.0, 0.0]), 2: (False, [6.0, 1.0], [0.1, 0.1]), 4: (False, [4.0, 0.0], [0.1, 0.1])}),
    (3, False, [9.0, 9.0, 9.0, 9.0], 'time limit',
     {0: (False, [1.0, 0.0], [0.0, 0.0]), 2: (False, [3.0, 0.0], [0.0, 0.0])}),
    (4, True, [1.0, 1.0], 'cut', {0: (False, [1.0, 0.0], [0.0, 0.0])}),
)
FAST_ACTIONS = ([0.0, 0.0], [1.0, 1.0])  # the fast action at even and odd steps


def write_run(run_dir, algo='tla', consistency_penalty=0.0, episodes=EPISODES, topics=None):
    os.makedirs(run_dir)
    with open(os.path.join(run_dir, 'config.yaml'), 'w') as f:
        f.write('algo: %s\nenv: Pendulum-v1\nslow_period: 2\nenergy_penalty: 1\nconsistency_penalty: %g\n'
                'discount: 0.5\nseed: 0\n' % (algo, consistency_penalty))
    stamp = [0]

    def write(bag, topic, msg):
        if topics is None or topic in topics:
            stamp[0] += 1
            bag.write(topic, msg, rospy.Time(100, stamp[0] * 1000))

    with rosbag.Bag(os.path.join(run_dir, 'evaluation.bag'), 'w') as bag:
        for episode, evaluation, rewards, end, windows in episodes:
            length = len(rewards)
            for step in range(length + 1):
                last = step == length
                write(bag, '/tla/observation', Observation(
                    episode=episode, step=step, reward=rewards[step - 1] if step else 0.0,
                    terminal=last and end == 'fell', truncated=last and end == 'time limit'))
                if last:
                    break
                if step in windows:
                    opened, q, slow = windows[step]
                    write(bag, '/tla/slow/action', Action(episode=episode, step=step, action=slow))
                write(bag, '/tla/gate', GateState(episode=episode, step=step, fast_active=opened,
                                                  window_start=step in windows, explored=not q,
                                                  q_values=q if step in windows else []))
                write(bag, '/tla/action', Action(episode=episode, step=step,
                                                 action=FAST_ACTIONS[step % 2] if opened else slow))
            if end != 'cut':
                write(bag, '/tla/episode', EpisodeStats(episode=episode, evaluation=evaluation, length=length,
                                                        terminal=end == 'fell', truncated=end == 'time limit'))


def gate_values(*args):
    return subprocess.run([sys.executable, SCRIPT] + list(args), capture_output=True, text=True, timeout=60)


class GateValuesTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix='gate_values_test_')
        self.run_dir = os.path.join(self.dir, 'run')

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def windows(self, *args):
        out = os.path.join(self.dir, 'windows.csv')
        result = gate_values(self.run_dir, '--csv', out, *args)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(out, newline='') as f:
            return result.stdout, {(int(r['episode']), int(r['step'])): r for r in csv.DictReader(f)}

    def test_the_realized_sum_is_the_gates_target(self):
        write_run(self.run_dir)
        stdout, rows = self.windows()
        # episode 1 falls at step 5: windows [0, 2) 1 + 2, [2, 4) 3 + 4 less 1 a step opened, and [4, 5)
        # opened, 5 less the full 2 the learner charges at the window's start
        self.assertAlmostEqual(float(rows[(1, 2)]['window_reward']), 5.0)
        self.assertAlmostEqual(float(rows[(1, 4)]['window_reward']), 3.0)
        self.assertAlmostEqual(float(rows[(1, 4)]['realized']), 3.0, msg='nothing follows a fall')
        self.assertAlmostEqual(float(rows[(1, 2)]['realized']), 5.0 + 0.5 * 3.0)
        self.assertAlmostEqual(float(rows[(1, 0)]['realized']), 3.0 + 0.5 * 6.5)
        # episode 2 reaches the time limit at step 5, its last window [4, 5) one step long: that window's
        # Q(keep) of 4 stands in for its realized sum, and so the final state is worth (4 - 1) / 0.5
        self.assertAlmostEqual(float(rows[(2, 4)]['window_reward']), 1.0)
        self.assertAlmostEqual(float(rows[(2, 4)]['realized']), 4.0)
        self.assertAlmostEqual(float(rows[(2, 2)]['realized']), 2.0 + 0.5 * 4.0)
        self.assertAlmostEqual(float(rows[(2, 0)]['realized']), (2.0 - 2.0) + 0.5 * 4.0)
        self.assertEqual(rows[(2, 0)]['open'], '1')
        self.assertEqual((rows[(1, 0)]['end'], rows[(2, 0)]['end']), ('fell', 'time limit'))
        self.assertNotIn((3, 0), rows, 'a training episode is read only with --training')
        self.assertNotIn((4, 0), rows, 'an episode the bag ends inside is left out')
        self.assertIn('(the bag ends inside them?): episodes 4', gate_values(self.run_dir).stderr)
        # the all-episodes row: 6 windows, 3 opened; Q(chosen) 10, 3, 2, 8, 6, 4
        all_row = next(line for line in stdout.splitlines() if line.startswith('all '))
        self.assertEqual(all_row.split()[1:3], ['6', '50.0'])
        self.assertAlmostEqual(float(all_row.split()[3]), (10 + 3 + 2 + 8 + 6 + 4) / 6.0)

    def test_the_consistency_penalty_is_charged_on_an_opened_windows_steps(self):
        write_run(self.run_dir, consistency_penalty=0.5)
        _, rows = self.windows('--max-action', '2')
        # window [2, 4): fast [0, 0] and [1, 1] against its slow [1, -1], mean |a - slow| 1 a step
        self.assertAlmostEqual(float(rows[(1, 2)]['window_reward']), 5.0 - 2 * 0.5 * 1.0 / 2)
        # window [4, 5): fast [0, 0] against its own slow [0.5, 0.5], not the window before's
        self.assertAlmostEqual(float(rows[(1, 4)]['window_reward']), 3.0 - 0.5 * 0.5 / 2)
        self.assertAlmostEqual(float(rows[(1, 0)]['window_reward']), 3.0, msg='a kept window is not charged')

    def test_training_episodes_are_read_when_asked(self):
        write_run(self.run_dir)
        _, rows = self.windows('--training')
        self.assertAlmostEqual(float(rows[(3, 2)]['realized']), 3.0)
        self.assertAlmostEqual(float(rows[(3, 0)]['realized']), 18.0 + 0.5 * 3.0)
        self.assertNotIn((4, 0), rows, 'an episode the bag ends inside is left out with --training too')

    def test_a_warm_up_window_without_values_is_skipped(self):
        write_run(self.run_dir, episodes=((1, True, [1.0, 1.0, 1.0, 1.0], 'fell',
                                          {0: (True, [], [0.0, 0.0]), 2: (False, [5.0, 1.0], [0.0, 0.0])}),))
        _, rows = self.windows()
        self.assertEqual(sorted(rows), [(1, 2)])
        self.assertAlmostEqual(float(rows[(1, 2)]['realized']), 2.0)

    def test_inputs_it_cannot_read_are_named(self):
        missing = gate_values(os.path.join(self.dir, 'nowhere'))
        self.assertEqual(missing.returncode, 1)
        self.assertIn('is not a directory', missing.stderr)

        write_run(self.run_dir, consistency_penalty=0.5)
        result = gate_values(self.run_dir)
        self.assertEqual(result.returncode, 2)
        self.assertIn('consistency_penalty', result.stderr)
        self.assertIn('--max-action', result.stderr)
        self.assertEqual(gate_values(self.run_dir, '--max-action', '0').returncode, 2)
        shutil.rmtree(self.run_dir)

        write_run(self.run_dir, algo='td3')
        result = gate_values(self.run_dir)
        self.assertEqual(result.returncode, 2)
        self.assertIn("algo is 'td3'", result.stderr)
        shutil.rmtree(self.run_dir)

        write_run(self.run_dir, episodes=((1, True, [1.0, 1.0], 'fell', {0: (False, [5.0], [0.0, 0.0])}),))
        result = gate_values(self.run_dir)
        self.assertEqual(result.returncode, 2)
        self.assertIn('q_values: expected 2 values [keep, open], got 1', result.stderr)
        shutil.rmtree(self.run_dir)

        write_run(self.run_dir, topics=('/tla/gate', '/tla/action', '/tla/episode'))
        result = gate_values(self.run_dir)
        self.assertEqual(result.returncode, 1)
        self.assertIn('has no /tla/observation', result.stderr)
        os.remove(os.path.join(self.run_dir, 'evaluation.bag'))
        result = gate_values(self.run_dir)
        self.assertEqual(result.returncode, 1)
        self.assertIn('has no *.bag', result.stderr)


if __name__ == '__main__':
    unittest.main()
