#!/usr/bin/env python3
"""An actor group on another host: the learner and actor_0 run here; actor_1 runs in a network
namespace of its own, joined by a veth pair with addresses this test assigns, and reaches the
learner only through ROS_MASTER_URI and ROS_IP (join.launch). Mid-run the link goes down for a
few seconds: the remote group keeps acting on the weights it holds, the learner keeps what it
received, and the run ends on both hosts. Skips, saying why, where network namespaces are not
allowed."""
import csv
import os
import re
import shutil
import subprocess
import tempfile
import time
import unittest

from launch_process import finish, stop

SMALL = 'start_steps=300 eval_frequency=1500 eval_episodes=2 hidden=[16,16] batch_size=16'


def ip(*args, namespace=None):
    command = (['ip', 'netns', 'exec', namespace] if namespace else []) + ['ip'] + list(args)
    return subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def read(path):
    with open(path) as f:
        return f.read()


def link_up(name):
    """Whether the link is up, as `ip link show` says."""
    shown = ip('-o', 'link', 'show', 'dev', name).stdout
    return 'state UP' in shown or ',UP' in shown.split('>')[0]


def namespaces_allowed():
    if os.geteuid() != 0:
        return 'network namespaces need root (CAP_NET_ADMIN); this test runs as uid %d' % os.geteuid()
    if shutil.which('ip') is None:
        return "the 'ip' command (Debian package iproute2) is not installed"
    probe = 'tla_probe%d' % os.getpid()
    made = subprocess.run(['ip', 'netns', 'add', probe], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if made.returncode != 0:
        return 'this machine does not allow network namespaces: ' + made.stdout.strip()
    subprocess.run(['ip', 'netns', 'del', probe])
    return None


class MultiMachine(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        why = namespaces_allowed()
        if why:
            raise unittest.SkipTest(why)

    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='tla_multi_machine_')
        tag = os.getpid() % 10000
        self.netns = 'tla%d' % tag
        self.host_link, self.remote_link = 'tlah%d' % tag, 'tlar%d' % tag
        subnet = '10.231.%d' % (os.getpid() % 250)
        self.host_ip, self.remote_ip = subnet + '.1', subnet + '.2'
        steps = [
            (None, ['netns', 'add', self.netns]),
            (None, ['link', 'add', self.host_link, 'type', 'veth', 'peer', 'name', self.remote_link]),
            (None, ['link', 'set', self.remote_link, 'netns', self.netns]),
            (None, ['addr', 'add', self.host_ip + '/24', 'dev', self.host_link]),
            (None, ['link', 'set', self.host_link, 'up']),
            (self.netns, ['addr', 'add', self.remote_ip + '/24', 'dev', self.remote_link]),
            (self.netns, ['link', 'set', self.remote_link, 'up']),
            (self.netns, ['link', 'set', 'lo', 'up']),
        ]
        for namespace, args in steps:
            done = ip(*args, namespace=namespace)
            if done.returncode != 0:
                self.tearDown()
                self.skipTest('could not set up the network namespace (ip %s): %s' % (' '.join(args), done.stdout))

    def tearDown(self):
        # Whatever outlived its launch (a rosout whose master has gone spins on a core): every
        # process of the test names its log directory under root.
        subprocess.run(['pkill', '-KILL', '-f', self.root], stderr=subprocess.DEVNULL)
        subprocess.run(['ip', 'netns', 'del', self.netns], stderr=subprocess.DEVNULL)  # takes the veth pair along
        subprocess.run(['ip', 'link', 'del', self.host_link], stderr=subprocess.DEVNULL)
        shutil.rmtree(self.root, ignore_errors=True)

    def env(self, own_ip, log):
        env = dict(os.environ, ROS_MASTER_URI='http://%s:%d' % (self.host_ip, self.port), ROS_IP=own_ip,
                   ROS_LOG_DIR=os.path.join(self.root, log))
        env.pop('ROS_HOSTNAME', None)
        return env

    def test_a_remote_group_joins_and_survives_a_link_drop(self):
        self.port = 11000 + os.getpid() % 5000
        run_dir = os.path.join(self.root, 'run')
        learner = subprocess.Popen(
            ['roslaunch', '-p', str(self.port), 'tla_ros', 'train.launch', 'mode:=async', 'actors:=2',
             'actors_here:=1', 'time_scale:=4', 'steps:=3000', 'run_dir:=' + run_dir, 'overrides:=' + SMALL],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=self.env(self.host_ip, 'host_log'),
            start_new_session=True)
        self.addCleanup(stop, learner)
        # The learner's config is on the master once it has started.
        deadline = time.time() + 60
        while time.time() < deadline:
            got = subprocess.run(['rosparam', 'get', '/tla/resolved_config'], stdout=subprocess.PIPE,
                                 stderr=subprocess.DEVNULL, env=self.env(self.host_ip, 'host_log'))
            if got.returncode == 0:
                break
            time.sleep(0.5)
        remote_log = os.path.join(self.root, 'remote.out')
        with open(remote_log, 'w') as out:
            remote = subprocess.Popen(
                ['ip', 'netns', 'exec', self.netns, 'roslaunch', 'tla_ros', 'join.launch', 'group:=1'],
                stdout=out, stderr=subprocess.STDOUT, text=True, env=self.env(self.remote_ip, 'remote_log'),
                start_new_session=True)
        self.addCleanup(stop, remote)
        # Each group's 1,500 steps take about 19 s at 80 Hz: drop the link in the middle of them.
        deadline = time.time() + 60
        while time.time() < deadline and 'sim: graph connected, starting' not in read(remote_log):
            time.sleep(0.2)
        time.sleep(6)
        before = read(remote_log)
        self.assertIn('sim: graph connected, starting', before)
        self.assertNotIn('run finished', before)
        self.assertEqual(ip('link', 'set', self.host_link, 'down').returncode, 0)
        link_down = not link_up(self.host_link)
        time.sleep(3)
        self.assertEqual(ip('link', 'set', self.host_link, 'up').returncode, 0)
        self.assertTrue(link_down, 'the link did not go down: ' + ip('-o', 'link', 'show', 'dev', self.host_link).stdout)
        code, host_out = finish(learner, 240)
        remote_code, _ = finish(remote, 60)
        remote_out = read(remote_log)
        self.assertEqual(code, 0, host_out[-4000:])
        self.assertEqual(remote_code, 0, 'the joined group did not end with the run:\n' + remote_out[-4000:])
        self.assertTrue(os.path.exists(os.path.join(run_dir, 'final_evaluation.txt')), host_out[-4000:])
        # The remote group took the learner's config, and stepped to its end through the drop.
        self.assertRegex(remote_out, r'sim: async: .*actor group 1 of 2')
        self.assertRegex(remote_out, r'sim: run finished after \d+ training steps')
        # Nothing it sent was lost: the connection outlived the drop, and the learner kept it all.
        found = re.search(r'async: (\d+) updates, .* (\d+) transitions dropped', host_out)
        self.assertIsNotNone(found, host_out[-4000:])
        self.assertEqual(int(found.group(2)), 0, host_out[-4000:])
        self.assertIn('3000 training steps in', host_out)
        # Its 1,500 steps make 7 whole 200-step episodes (odd ids), every one recorded.
        with open(os.path.join(run_dir, 'episodes.csv')) as f:
            remote_episodes = [r for r in csv.DictReader(f) if r['evaluation'] == '0' and int(r['episode']) % 2 == 1]
        self.assertEqual(len(remote_episodes), 7, host_out[-4000:])


if __name__ == '__main__':
    unittest.main()
