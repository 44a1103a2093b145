#!/usr/bin/env python3
"""While a sync run goes on, publishes on every public topic of the graph, from a node that owns
none of them: for each message type, copies of the latest real message with each field varied
alone (wrong lengths, NaN, +-inf, 1e30, zero / maximum / previous / next ids, unknown enum
values), and well-formed copies with the current ids. Checks that every node stays alive, that
each counts the foreign messages it was sent, that the run finishes, and that its final weights,
episodes.csv and progress.csv are byte for byte those of tla_train on the same config."""
import copy
import filecmp
import math
import os
import subprocess
import threading
import time
import unittest

import rosgraph_msgs.msg
import rosnode
import rospy
import rostest
from std_msgs.msg import String
from tla_msgs.msg import (Action, EpisodeStats, GateState, LearnerStatus, NodeStatus, Observation, PolicyWeights,
                          SimState, Transition)

NODES = ['sim', 'slow_policy', 'fast_policy', 'switch', 'learner']
TOPICS = {  # topic: (type, the nodes that subscribe to it)
    '/tla/observation': (Observation, ['slow_policy', 'fast_policy', 'switch', 'learner']),
    '/tla/slow/action': (Action, ['switch']),
    '/tla/fast/action': (Action, ['switch']),
    '/tla/gate': (GateState, ['fast_policy']),
    '/tla/action': (Action, ['sim']),
    '/tla/transition': (Transition, ['learner']),
    '/tla/weights/slow': (PolicyWeights, ['slow_policy']),
    '/tla/weights/fast': (PolicyWeights, ['fast_policy']),
    '/tla/weights/gate': (PolicyWeights, ['switch']),
    '/tla/episode': (EpisodeStats, ['learner']),
    '/tla/sim/checkpoint': (SimState, ['learner']),
    '/tla/sim/resume': (SimState, ['sim']),
    '/tla/learner/status': (LearnerStatus, ['sim']),
}
INT_LIMITS = {'uint8': 2**8 - 1, 'uint32': 2**32 - 1, 'uint64': 2**64 - 1, 'int32': 2**31 - 1, 'int64': 2**63 - 1}


def variants(msg):
    """Copies of msg, each with one field changed: the malformed kinds of the battery."""
    out = []
    for field, kind in zip(msg.__slots__, msg._slot_types):
        value = getattr(msg, field)

        def varied(new):
            m = copy.deepcopy(msg)
            setattr(m, field, new)
            out.append(m)
        if kind.endswith('[]'):
            base = list(value)
            element = kind[:-2]
            varied([])
            varied(base + [base[-1] if base else 0])
            if element.startswith('float'):
                for bad in (float('nan'), float('inf'), -float('inf'), 1e30):
                    varied([bad] + base[1:] if base else [bad])
            elif element == 'uint8':
                varied(bytes(b ^ 0x5A for b in base) if base else b'\x01')
        elif kind.startswith('float'):
            for bad in (float('nan'), float('inf'), -float('inf'), 1e30):
                varied(bad)
        elif kind in INT_LIMITS:
            for bad in (0, INT_LIMITS[kind], max(value - 1, 0), min(value + 1, INT_LIMITS[kind]), 7):
                varied(bad)
        elif kind == 'bool':
            varied(not value)
        elif kind == 'string':
            varied('')
            varied('bogus')
    return out


class ForgedInput(unittest.TestCase):
    def setUp(self):
        self.latest = {}
        self.status = {}
        self.lock = threading.Lock()
        for topic, (kind, _) in TOPICS.items():
            rospy.Subscriber(topic, kind, self.keep(topic), queue_size=10)
        rospy.Subscriber('/tla/node_status', NodeStatus, lambda m: self.status.__setitem__(m.node, m), queue_size=100)
        self.publishers = {topic: rospy.Publisher(topic, kind, queue_size=100) for topic, (kind, _) in TOPICS.items()}
        self.publishers['/tla/ready'] = rospy.Publisher('/tla/ready', String, queue_size=10)
        self.publishers['/clock'] = rospy.Publisher('/clock', rosgraph_msgs.msg.Clock, queue_size=10)
        self.kinds = set()

    def keep(self, topic):
        def store(msg):
            with self.lock:
                self.latest[topic] = msg
        return store

    def current_ids(self):
        with self.lock:
            obs = self.latest.get('/tla/observation')
        return (obs.episode, obs.step, obs.total_steps) if obs else None

    def forge_round(self):
        ids = self.current_ids()
        if ids is None:
            return
        episode, step, total = ids
        for topic, (kind, _) in TOPICS.items():
            with self.lock:
                # The learner sends the sim a resume point only when a run goes back to one: a
                # checkpoint part has the same type.
                real = self.latest.get(topic) or (self.latest.get('/tla/sim/checkpoint') if topic == '/tla/sim/resume' else None)
            if real is None:
                continue
            msg = copy.deepcopy(real)
            # Well formed, with the ids the graph is at.
            for field, value in (('episode', episode), ('step', step), ('total_step', total), ('total_steps', total)):
                if hasattr(msg, field):
                    setattr(msg, field, value)
            batch = [msg] + variants(msg)
            for i, forged in enumerate(batch):
                self.kinds.add((topic, i))
                self.publishers[topic].publish(forged)
        self.publishers['/tla/ready'].publish(String(data='learner'))
        self.publishers['/clock'].publish(rosgraph_msgs.msg.Clock())

    def test_nothing_from_outside_changes_the_run(self):
        root = rospy.get_param('~run_dir')
        graph = os.path.join(root, 'graph')
        final = os.path.join(graph, 'final_evaluation.txt')
        deadline = time.time() + 400
        while self.current_ids() is None and time.time() < deadline:
            time.sleep(0.05)
        self.assertIsNotNone(self.current_ids(), 'the run did not start')
        rounds = 0
        while not os.path.exists(final) and time.time() < deadline and not rospy.is_shutdown():
            self.forge_round()
            rounds += 1
            time.sleep(0.05)
        self.assertTrue(os.path.exists(final), 'the run did not finish under forged input')
        rospy.loginfo('forged_input: %d rounds of %d kinds of message', rounds, len(self.kinds))
        print('forged_input: %d kinds of forged message over %d topics, %d rounds' %
              (len(self.kinds), len(TOPICS) + 2, rounds))

        alive = rosnode.get_node_names()
        for node in NODES:
            self.assertIn('/tla/' + node, alive, node + ' died')
        time.sleep(1.5)  # a last status from each node
        for topic, (_, subscribers) in TOPICS.items():
            for node in subscribers:
                self.assertIn(node, self.status, 'no status from ' + node)
                self.assertGreater(self.status[node].foreign, 0, node + ' counted no foreign message')

        trainer = os.path.join(root, 'trainer')
        out = subprocess.run(['rosrun', 'tla_core', 'tla_train', '--config', os.path.join(graph, 'config.yaml'),
                              '--run-dir', trainer], capture_output=True, text=True, timeout=300)
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        for name in ['weights/slow.bin', 'weights/fast.bin', 'weights/gate.bin', 'episodes.csv', 'progress.csv']:
            self.assertTrue(filecmp.cmp(os.path.join(graph, name), os.path.join(trainer, name), shallow=False),
                            name + ' differs from the undisturbed run')


if __name__ == '__main__':
    rospy.init_node('forged_input_test')
    rostest.rosrun('tla_ros', 'forged_input', ForgedInput)
