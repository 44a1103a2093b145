#!/usr/bin/env python3
"""deploy.launch: a trained Pendulum-v1 controller on a robot's topics, with no learner and no
sim. Against the sim's robot mode (JointState in real time, Float64MultiArray commands) its
returns are evaluate.launch's on the same start states, as one nodelet manager and as
processes; against a scripted robot it refuses bad observations, sends the safe command when
they stop, and stops and starts commanding on its enable service."""
import json
import os
import re
import shutil
import statistics
import subprocess
import tempfile
import unittest

from launch_process import finish, free_port

EPISODES = 3
EVALUATION = re.compile(r'evaluation of \S+\s+%d\s+(-?[0-9.]+)\s+([0-9.]+)' % EPISODES)
ROBOT_EPISODE = re.compile(r'sim: robot episode \d+: return (-?[0-9.]+), (\d+) steps, (\d+) held')
HERE = os.path.dirname(os.path.abspath(__file__))


class Deploy(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = tempfile.mkdtemp(prefix='tla_deploy_')
        cls.run_dir = os.path.join(cls.root, 'run')
        # A short run, trained enough that its returns differ from episode to episode.
        subprocess.run(['rosrun', 'tla_core', 'tla_train', '--env', 'Pendulum-v1', '--seed', '0', '--steps', '3000',
                        '--set', 'start_steps=500', '--set', 'eval_frequency=3000', '--set', 'eval_episodes=2',
                        '--set', 'hidden=[64,64]', '--set', 'batch_size=64', '--run-dir', cls.run_dir],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.root, ignore_errors=True)

    def environment(self):
        port = free_port()
        return port, dict(os.environ, ROS_LOG_DIR=os.path.join(self.root, 'log'),
                          ROS_MASTER_URI='http://localhost:%d' % port)

    def launch(self, launch_file, *args, seconds=120):
        port, env = self.environment()
        proc = subprocess.Popen(['roslaunch', '-p', str(port), 'tla_ros', launch_file, 'run:=' + self.run_dir] + list(args),
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                                start_new_session=True)
        code, out = finish(proc, seconds)
        if code is None:
            self.fail('%s did not end:\n%s' % (launch_file, out[-4000:]))
        return code, out

    def evaluation(self):
        code, out = self.launch('evaluate.launch', 'episodes:=%d' % EPISODES)
        self.assertEqual(code, 0, out[-3000:])
        found = EVALUATION.search(out)
        self.assertIsNotNone(found, out[-3000:])
        return float(found.group(1)), float(found.group(2))

    def check_closed_loop(self, nodelet):
        mean, std = self.evaluation()
        code, out = self.launch('deploy.launch', 'robot_sim:=true', 'sim_episodes:=%d' % EPISODES, 'time_scale:=4',
                                'nodelet:=%s' % nodelet)
        self.assertEqual(code, 0, out[-3000:])
        episodes = [(float(r), int(n), int(h)) for r, n, h in ROBOT_EPISODE.findall(out)]
        self.assertEqual(len(episodes), EPISODES, out[-3000:])
        self.assertTrue(all(n == 200 for _, n, _ in episodes), episodes)
        self.assertIn('loaded the gate weights from', out)
        self.assertNotRegex(out, r'\]: learner: ')  # no learner ran
        returns = [r for r, _, _ in episodes]
        held = sum(h for _, _, h in episodes)
        if held == 0:
            # Every command in time: the very episodes evaluate.launch ran, to the table's digits.
            self.assertAlmostEqual(statistics.mean(returns), mean, delta=0.006, msg=(returns, mean))
            self.assertAlmostEqual(statistics.pstdev(returns), std, delta=0.006, msg=(returns, std))
        else:
            # A step whose command came late held the last one, as a robot would: close, not equal.
            self.assertLess(abs(statistics.mean(returns) - mean), 0.1 * abs(mean) + 5.0, (returns, mean, held))
        self.assertGreater(statistics.pstdev(returns), 1.0, 'the start states differ, so should the returns')

    def test_closed_loop_in_one_manager_matches_evaluate(self):
        self.check_closed_loop('true')

    def test_closed_loop_as_processes_matches_evaluate(self):
        self.check_closed_loop('false')

    def test_bad_observations_timeout_and_enable(self):
        port, env = self.environment()
        deploy = subprocess.Popen(['roslaunch', '-p', str(port), 'tla_ros', 'deploy.launch', 'run:=' + self.run_dir],
                                  stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                                  start_new_session=True)
        try:
            probe = subprocess.run([os.path.join(HERE, 'deploy_probe.py')], env=env, text=True, timeout=120,
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
            # What the monitor shows of the graph now: the robot gone quiet, the safe action out.
            screen = subprocess.run(['rosrun', 'tla_ros', 'monitor', '--once', '--wait', '2.5'], env=env, text=True,
                                    timeout=60, stdout=subprocess.PIPE, stderr=subprocess.STDOUT).stdout
        finally:
            _, out = finish(deploy, 0)
        self.assertIn('deploy: enabled  TIMED OUT (safe command)  observations ', screen)
        self.assertIn('rejected 3', screen)
        self.assertEqual(probe.returncode, 0, probe.stdout + out[-3000:])
        seen = json.loads(probe.stdout.strip().splitlines()[-1])
        good = seen['good']
        self.assertGreaterEqual(len(good), 18, seen)  # one per observation (the first may come before)
        self.assertTrue(all(len(c) == 1 and -2.0 <= c[0] <= 2.0 for c in good), good)
        self.assertGreaterEqual(seen['gates'], 18, seen)
        # Refused, each named, and the next good one answered.
        self.assertEqual(seen['after_bad'], [], seen)
        self.assertEqual(len(seen['good_after_bad']), 1, seen)
        self.assertIn("position of joint 'hinge': expected a finite number", out)
        self.assertIn("name: expected joint 'hinge' in the JointState", out)
        self.assertIn('velocity: expected 1 values (one per name), got 0', out)
        # Silence: after the timeout the safe command (zeros), and a WARN saying so, once.
        self.assertGreater(len(seen['silence']), 3, seen)
        self.assertTrue(all(c == [0.0] for c in seen['silence']), seen['silence'])
        before_the_end = out.split('robot_bridge: commanding')[0]
        self.assertEqual(before_the_end.count('no robot observation on /joint_states for 0.500 s'), 1, out[-3000:])
        self.assertTrue(any(c != [0.0] for c in seen['resumed']), seen)
        # Disabled: the safe command once, then nothing until enabled again.
        self.assertEqual(seen['on_disable'], [[0.0]], seen)
        self.assertEqual(seen['disabled'], [], seen)
        self.assertGreaterEqual(len(seen['enabled_again']), 9, seen)
        status = seen['status']
        self.assertIsNotNone(status, seen)
        self.assertEqual(status['rejected'], 3, status)
        self.assertTrue(status['enabled'])
        self.assertEqual(status['slow_steps'] + status['fast_steps'], status['observations'] - 0, status)
        self.assertGreater(status['slow_latency_p50'], 0.0, status)

    def test_a_bad_adapter_is_refused_by_its_key(self):
        bad = os.path.join(self.root, 'bad_adapter.yaml')
        with open(bad, 'w') as f:
            f.write('entries:\n  - {joint: hinge, field: torque}\n  - {joint: hinge}\n  - {joint: hinge}\n')
        # The bridge is required: its refusal ends the launch (launch() fails if it does not end).
        _, out = self.launch('deploy.launch', 'adapter:=' + bad, 'nodelet:=false', seconds=60)
        self.assertIn("entries[0].field: expected position, velocity or effort, got 'torque'", out)


if __name__ == '__main__':
    unittest.main()
