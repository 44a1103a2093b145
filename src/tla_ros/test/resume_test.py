#!/usr/bin/env python3
"""Kills a training launch with SIGKILL, every process of it at once, then launches it again with
resume:=true on the same run directory: the run ends on the final weights, episodes.csv and
progress.csv of tla_train's uninterrupted run on the same config, byte for byte. Once inside an
episode (just after the checkpoint at 1000 steps of 6000), once inside the write of the checkpoint at 1600
steps (the learner's crash_at point, as a process killed while writing). The learning starts at
700 steps, so the first checkpoint (at 600) falls in the warm-up, which updates nothing."""
import filecmp
import os
import signal
import subprocess
import time
import unittest

import rospy
import rostest

OVERRIDES = 'start_steps=700 eval_frequency=500 eval_episodes=2 hidden=[64,48] batch_size=64 replay_capacity=20000'
FILES = ['weights/slow.bin', 'weights/fast.bin', 'weights/gate.bin', 'episodes.csv', 'progress.csv']


def launch(run_dir, *extra):
    args = ['roslaunch', 'tla_ros', 'train.launch', 'steps:=6000', 'seed:=5', 'run_dir:=' + run_dir,
            'overrides:=' + OVERRIDES] + list(extra)
    log = open(os.path.join(os.path.dirname(run_dir), os.path.basename(run_dir) + '.log'), 'a')
    return subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT)


def kill_all(process):
    """SIGKILL to a launch and every process under it at once (roslaunch starts each node in a
    session of its own, so its process group does not reach them)."""
    children = {}
    for entry in os.listdir('/proc'):
        if entry.isdigit():
            try:
                with open('/proc/%s/stat' % entry) as f:
                    parent = int(f.read().rsplit(')', 1)[1].split()[1])
                children.setdefault(parent, []).append(int(entry))
            except (OSError, ValueError, IndexError):
                pass
    doomed, todo = [], [process.pid]
    while todo:
        pid = todo.pop()
        doomed.append(pid)
        todo.extend(children.get(pid, []))
    for pid in doomed:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    process.wait()


def wait_for(path, process, timeout=120):
    deadline = time.time() + timeout
    while not os.path.exists(path) and time.time() < deadline and process.poll() is None:
        time.sleep(0.02)
    return os.path.exists(path)


class Resume(unittest.TestCase):
    def setUp(self):
        self.root = rospy.get_param('~run_dir')
        os.makedirs(self.root, exist_ok=True)

    def reference(self, config):
        trainer = os.path.join(self.root, 'trainer')
        if not os.path.exists(os.path.join(trainer, 'final_evaluation.txt')):
            out = subprocess.run(['rosrun', 'tla_core', 'tla_train', '--config', config, '--run-dir', trainer],
                                 capture_output=True, text=True, timeout=300)
            self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        return trainer

    def resume_and_compare(self, run_dir):
        again = launch(run_dir, 'resume:=true')
        self.assertTrue(wait_for(os.path.join(run_dir, 'final_evaluation.txt'), again), 'the resumed run did not finish')
        again.wait(timeout=60)
        trainer = self.reference(os.path.join(run_dir, 'config.yaml'))
        for name in FILES:
            self.assertTrue(filecmp.cmp(os.path.join(run_dir, name), os.path.join(trainer, name), shallow=False),
                            name + ' differs from the uninterrupted run')

    def test_killed_inside_an_episode(self):
        run_dir = os.path.join(self.root, 'episode')
        first = launch(run_dir)
        self.assertTrue(wait_for(os.path.join(run_dir, 'resume', 'step_1000', 'MANIFEST'), first))
        kill_all(first)
        self.assertFalse(os.path.exists(os.path.join(run_dir, 'final_evaluation.txt')), 'the run ended before the kill')
        self.resume_and_compare(run_dir)

    def test_killed_inside_a_checkpoint_write(self):
        run_dir = os.path.join(self.root, 'write')
        # The learner ends its process inside the write (the whole manager with it); what is left
        # of the launch is killed as a crash of the machine would end it. The launch does not set
        # this parameter, so it stays from here.
        rospy.set_param('/tla/learner/crash_at', 'checkpoint:1600:state')
        first = launch(run_dir)
        deadline = time.time() + 120
        while first.poll() is None and time.time() < deadline:
            time.sleep(0.05)
        kill_all(first)
        rospy.delete_param('/tla/learner/crash_at')
        self.assertTrue(os.path.exists(os.path.join(run_dir, 'resume', 'step_1600', 'state.bin')))
        self.assertFalse(os.path.exists(os.path.join(run_dir, 'resume', 'step_1600', 'MANIFEST')))
        self.assertFalse(os.path.exists(os.path.join(run_dir, 'final_evaluation.txt')))
        self.resume_and_compare(run_dir)


if __name__ == '__main__':
    rospy.init_node('resume_test')
    rostest.rosrun('tla_ros', 'resume', Resume)
