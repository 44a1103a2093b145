#!/usr/bin/env python3
"""The monitor's screen from the graph's messages (scripts/monitor's MonitorState, no ROS): the
gate timeline of the current episode, its counts, steps per second, the last evaluation and a
deployment's status."""
import importlib.machinery
import importlib.util
import os
import unittest
from types import SimpleNamespace

HERE = os.path.dirname(os.path.abspath(__file__))
_loader = importlib.machinery.SourceFileLoader('monitor', os.path.join(HERE, '..', 'scripts', 'monitor'))
_spec = importlib.util.spec_from_loader('monitor', _loader)
monitor = importlib.util.module_from_spec(_spec)
_loader.exec_module(monitor)


def gate(episode, step, fast, window_start, decisions, slow_steps, fast_steps):
    return SimpleNamespace(episode=episode, step=step, fast_active=fast, window_start=window_start,
                           decisions=decisions, slow_steps=slow_steps, fast_steps=fast_steps)


def episode(number, evaluation, total_steps, episode_return, decisions=10):
    return SimpleNamespace(episode=number, evaluation=evaluation, total_steps=total_steps, episode_return=episode_return,
                           length=200, decisions=decisions, fast_steps=3)


class Monitor(unittest.TestCase):
    def setUp(self):
        self.now = 100.0
        self.state = monitor.MonitorState(clock=lambda: self.now)

    def feed_window(self, episode_number, first_step, open_gate, counts):
        """A 3-step window: the slow action held, or the gate open for all of it."""
        for i in range(3):
            self.state.on_gate(gate(episode_number, first_step + i, open_gate, i == 0, *counts))
            counts[0] += 1 if (open_gate or i == 0) else 0
            counts[1] += 1 if i == 0 else 0
            counts[2] += 1 if open_gate else 0
            self.now += 0.01

    def test_the_timeline_and_counts_of_the_current_episode(self):
        counts = [0, 0, 0]
        self.feed_window(7, 0, False, counts)
        self.feed_window(7, 3, True, counts)
        self.feed_window(7, 6, False, counts)
        lines = self.state.lines(width=80, height=24)
        self.assertIn('episode 7  step 8   decisions 5   fast steps 3   windows 3', lines[2])
        self.assertEqual(lines[3], '...###...')
        self.assertAlmostEqual(self.state.steps_per_second(), 4.5)  # 9 steps within the last 2 s
        # A new episode starts a new timeline.
        self.state.on_gate(gate(8, 0, True, True, 0, 0, 0))
        self.assertEqual(self.state.lines()[3], '#')

    def test_a_long_episode_shows_its_last_steps(self):
        for step in range(500):
            self.state.on_gate(gate(1, step, step % 10 == 0, step % 10 == 0, 0, 0, 0))
        lines = self.state.lines(width=20, height=10)
        # One row of 20 cells fits: the newest 20 steps, and a line saying so.
        self.assertIn(''.join('#' if step % 10 == 0 else '.' for step in range(480, 500)), lines)
        self.assertTrue(any(line.startswith('(the last 20 of 500') for line in lines), lines)
        self.assertLessEqual(max(len(line) for line in lines), 20)

    def test_the_last_evaluation_groups_its_episodes(self):
        self.state.on_episode(episode(1, True, 0, -900.0))
        self.state.on_episode(episode(2, False, 200, -1200.0))
        self.state.on_episode(episode(3, True, 2500, -200.0, decisions=40))
        self.state.on_episode(episode(4, True, 2500, -100.0, decisions=20))
        text = '\n'.join(self.state.lines(width=120))
        self.assertIn('last evaluation at 2500 steps: return -150.00 (std 50.00) over 2 episodes, 30.0 decisions', text)
        self.assertIn('last episode 4 (evaluation): return -100.00', text)

    def test_a_deployment_shows_its_state_and_latencies(self):
        self.state.on_deploy(SimpleNamespace(enabled=False, timed_out=True, observations=50, commands=40, rejected=2,
                                             late_actions=1, slow_latency_p50=2e-5, slow_latency_p99=1e-4,
                                             fast_latency_p50=4e-5, fast_latency_p99=2e-4))
        text = '\n'.join(self.state.lines(width=120))
        self.assertIn('no gate messages yet', text)
        self.assertIn('deploy: DISABLED  TIMED OUT (safe command)  observations 50  commands 40  rejected 2  late 1', text)
        self.assertIn('slow p50 0.020 p99 0.100 | fast p50 0.040 p99 0.200', text)


if __name__ == '__main__':
    unittest.main()
