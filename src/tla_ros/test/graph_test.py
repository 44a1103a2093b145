#!/usr/bin/env python3
"""The node graph runs a short TLA training: slow actions at every window start, a gate state
and a transition for every step, slow weights current at every window start, and a readable bag."""
import math
import os
import struct
import time
import unittest
from collections import defaultdict

import rosbag
import rospy
from std_msgs.msg import String
import rostest
from tla_msgs.msg import Action, EpisodeStats, GateState, Observation, Transition


def weights_versions(buff):
    """(version, valid_through) of a serialized tla_msgs/PolicyWeights: after the agent string."""
    (agent_length,) = struct.unpack_from('<I', buff, 0)
    return struct.unpack_from('<QQ', buff, 4 + agent_length)


class GraphTest(unittest.TestCase):
    def setUp(self):
        self.slow = defaultdict(int)
        self.gates = defaultdict(int)
        self.transitions = []
        self.versions = []
        self.episodes = []
        self.observations = []
        subscribers = [
            rospy.Subscriber('/tla/slow/action', Action, lambda m: self.slow.__setitem__(m.episode, self.slow[m.episode] + 1), queue_size=10000),
            rospy.Subscriber('/tla/gate', GateState, lambda m: self.gates.__setitem__(m.episode, self.gates[m.episode] + 1), queue_size=10000),
            rospy.Subscriber('/tla/transition', Transition, lambda m: self.transitions.append((m.total_step, m.episode, m.step)), queue_size=10000),
            # Raw, reading only the version fields: deserializing every network made this
            # listener fall more than the publisher's queue behind on a loaded machine.
            rospy.Subscriber('/tla/weights/slow', rospy.AnyMsg, lambda m: self.versions.append(weights_versions(m._buff)), queue_size=10000),
            rospy.Subscriber('/tla/episode', EpisodeStats, lambda m: self.episodes.append(m), queue_size=10000),
            rospy.Subscriber('/tla/observation', Observation, lambda m: self.observations.append((m.step, m.act, m.mode, m.weights_version)), queue_size=10000),
        ]
        # A subscription connects to its publisher some time after it is made: wait for every
        # one (the graph's nodes advertise before they announce themselves ready).
        deadline = time.time() + 60
        while any(s.get_num_connections() == 0 for s in subscribers) and time.time() < deadline:
            time.sleep(0.1)
        # The sim waits for this announcement (ready_nodes), so nothing above is missed.
        self.ready = rospy.Publisher('/tla/ready', String, queue_size=1, latch=True)
        self.ready.publish(String(data='graph_test'))

    def test_graph_runs_the_algorithm(self):
        steps = rospy.get_param('~steps')
        start = rospy.get_param('~start_steps')
        tau = rospy.get_param('~slow_period')
        run_dir = rospy.get_param('~run_dir')
        deadline = time.time() + 360
        final = os.path.join(run_dir, 'final_evaluation.txt')
        while not os.path.exists(final) and time.time() < deadline and not rospy.is_shutdown():
            time.sleep(0.5)
        self.assertTrue(os.path.exists(final), 'the run did not finish: no ' + final)
        # rospy runs each subscription on a thread of its own, so the last episode's stats can
        # arrive while its gate states still wait in their queue (seen on a slower machine a
        # second after the run ended). Wait until every topic has caught up with the episodes
        # heard of; a lost message still fails below, once this wait gives up.
        def caught_up():
            return len(self.transitions) >= steps and all(
                self.gates[e.episode] >= e.length and self.slow[e.episode] >= math.ceil(e.length / tau)
                for e in self.episodes)
        settle_deadline = time.time() + 30
        while not caught_up() and time.time() < settle_deadline:
            time.sleep(0.2)
        time.sleep(0.5)  # anything beyond the counts (an extra message) fails below as well

        # Training episodes that ran completely while this test listened.
        train = [e for e in self.episodes if not e.evaluation]
        self.assertEqual(len(train), steps // 200)
        for e in train:
            self.assertEqual(self.slow[e.episode], math.ceil(e.length / tau), 'slow actions of episode %d' % e.episode)
            self.assertEqual(e.slow_steps, math.ceil(e.length / tau))
            self.assertEqual(self.gates[e.episode], e.length, 'gate states of episode %d' % e.episode)
        evals = [e for e in self.episodes if e.evaluation]
        for e in evals:
            self.assertEqual(self.slow[e.episode], math.ceil(e.length / tau))
            self.assertEqual(self.gates[e.episode], e.length)

        # One transition per training step, in order, none lost.
        totals = [t[0] for t in self.transitions]
        self.assertEqual(totals, list(range(steps)))

        # Each message of the slow actor stays current through its valid_through, and the next
        # one starts after it ends. The learner sends the initial weights once, at its start,
        # most likely before this test subscribed: the topic hands a new subscriber the latest
        # weights, as a latched one does. After that it sends the slow actor only for a window
        # start that asks for a version its last message does not cover: every acting window
        # start is covered, in at most one message per acting window start, where one after each
        # update that steps the actor would be half as many as updates.
        self.assertEqual(self.versions[0][0], 0)
        for (version, through), (next_version, _) in zip(self.versions, self.versions[1:]):
            self.assertGreaterEqual(through, version)
            self.assertGreater(next_version, through, 'versions %s' % self.versions)
        needed = sorted({v for step, act, mode, v in self.observations
                         if act and mode != Observation.MODE_WARMUP and step % tau == 0})
        updates = steps - start
        self.assertGreater(len(needed), updates // tau)
        for v in needed:
            self.assertTrue(any(version <= v <= through for version, through in self.versions),
                            'no slow weights current at version %d: %s' % (v, self.versions))
        self.assertLessEqual(len(self.versions), len(needed) + 1)
        self.assertLess(len(self.versions), updates // 2)

        # progress.csv has the evaluations at 0, 1200 and 2400 steps.
        with open(os.path.join(run_dir, 'progress.csv')) as f:
            rows = f.read().strip().split('\n')[1:]
        self.assertEqual([int(r.split(',')[0]) for r in rows], [0, 1200, 2400])

        # The bag is closed after the final evaluation and readable.
        bag_path = os.path.join(run_dir, 'episodes.bag')
        while time.time() < deadline:
            try:
                bag = rosbag.Bag(bag_path)
                break
            except Exception:  # still being written
                time.sleep(0.5)
        info = bag.get_type_and_topic_info().topics
        for topic in ['/tla/observation', '/tla/slow/action', '/tla/action', '/tla/gate', '/tla/episode']:
            self.assertIn(topic, info)
        self.assertGreaterEqual(info['/tla/action'].message_count, steps)
        stats = [m for _, m, _ in bag.read_messages(topics=['/tla/episode'])]
        self.assertEqual(sum(1 for m in stats if m.evaluation), 6)
        bag.close()


if __name__ == '__main__':
    rospy.init_node('graph_test')
    rostest.rosrun('tla_ros', 'graph', GraphTest)
