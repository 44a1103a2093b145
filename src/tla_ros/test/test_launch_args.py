#!/usr/bin/env python3
"""The parameters train.launch and join.launch set (roslaunch --dump-params, no master, no node
started): the run's arguments reach every actor group's namespace (the seed as seed + group), and
the included files' own arguments (config_from, ends_launch, last) take the values the including
file sets, whatever the command line says (pass_all_args would hand them on)."""
import subprocess
import unittest

import yaml


def params(launch, *args):
    done = subprocess.run(['roslaunch', '--dump-params', 'tla_ros', launch] + list(args), capture_output=True,
                          text=True, timeout=120)
    if done.returncode != 0:
        raise AssertionError('roslaunch --dump-params %s %s: %s%s' % (launch, ' '.join(args), done.stdout, done.stderr))
    return yaml.safe_load(done.stdout)


class LaunchArgs(unittest.TestCase):
    def test_the_run_arguments_reach_every_actor_group(self):
        p = params('train.launch', 'mode:=async', 'actors:=3', 'seed:=4', 'env:=Hopper-v2', 'time_scale:=10',
                   'overrides:=batch_size=128')
        for ns, seed, group in (('/tla', '4', '0'), ('/actor_0', '4', '0'), ('/actor_1', '5', '1'),
                                ('/actor_2', '6', '2')):
            self.assertEqual(p[ns + '/env'], 'Hopper-v2', ns)
            self.assertEqual(p[ns + '/seed'], seed, ns)
            self.assertEqual(p[ns + '/actor_group'], group, ns)
            self.assertEqual(p[ns + '/actor_groups'], '3', ns)
            self.assertEqual(p[ns + '/config_overrides'], 'batch_size=128', ns)
            self.assertEqual(p[ns + '/time_scale'], '10', ns)
            self.assertEqual(p[ns + '/mode'], 'async', ns)
        self.assertNotIn('/actor_3/env', p)

    def test_the_included_files_arguments_are_not_taken_from_the_command_line(self):
        p = params('train.launch', 'mode:=async', 'actors:=2', 'config_from:=/foo', 'ends_launch:=true', 'last:=5',
                   'group:=3')
        self.assertFalse([k for k in p if k.endswith('config_from') or k.endswith('ends_launch')], p)
        self.assertEqual(sorted({k.split('/')[1] for k in p if k.endswith('/env')}), ['actor_0', 'actor_1', 'tla'])
        # resume is the learner's: the actor groups go on with the sims where they are
        p = params('train.launch', 'mode:=async', 'actors:=2', 'resume:=true')
        self.assertEqual(p['/actor_1/resume'], False)

    def test_join_takes_the_learners_config_whatever_the_command_line_says(self):
        p = params('join.launch', 'group:=1', 'count:=2', 'env:=X', 'seed:=9', 'resume:=true')
        for ns, group in (('/actor_1', 1), ('/actor_2', 2)):
            self.assertEqual(p[ns + '/config_from'], '/tla/resolved_config', ns)
            self.assertEqual(p[ns + '/actor_group'], group, ns)
            self.assertEqual(p[ns + '/sim/ends_launch'], True, ns)
            self.assertEqual(p[ns + '/resume'], False, ns)
            self.assertNotIn(ns + '/env', p)
        self.assertNotIn('/actor_3/config_from', p)


if __name__ == '__main__':
    unittest.main()
