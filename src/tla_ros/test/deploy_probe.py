#!/usr/bin/env python3
"""A robot for test_deploy.py, against deploy.launch of a Pendulum-v1 run: it publishes
JointStates, bad ones among them, stops and resumes, turns commanding off and on through the
enable service, and prints what came back on the command topic, /tla/gate and
/tla/deploy/status as one JSON object."""
import json
import sys
import threading
import time

import rospy
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray
from std_srvs.srv import SetBool
from tla_msgs.msg import DeployStatus, GateState


class Probe:
    def __init__(self):
        self.lock = threading.Lock()
        self.commands = []  # (time, values)
        self.gates = 0
        self.status = None
        self.pub = rospy.Publisher('/joint_states', JointState, queue_size=100, tcp_nodelay=True)
        rospy.Subscriber('/tla/robot/command', Float64MultiArray, self.on_command, tcp_nodelay=True)
        rospy.Subscriber('/tla/gate', GateState, self.on_gate)
        rospy.Subscriber('/tla/deploy/status', DeployStatus, self.on_status)

    def on_command(self, msg):
        with self.lock:
            self.commands.append((time.time(), list(msg.data)))

    def on_gate(self, _):
        with self.lock:
            self.gates += 1

    def on_status(self, msg):
        with self.lock:
            self.status = msg

    def send(self, names=('hinge',), position=(0.3,), velocity=(0.1,)):
        self.pub.publish(JointState(name=list(names), position=list(position), velocity=list(velocity)))

    def good(self, count, period=0.05):
        for i in range(count):
            self.send(position=(0.3 + 0.01 * i,))
            time.sleep(period)

    def since(self, start):
        with self.lock:
            return [values for stamp, values in self.commands if stamp >= start]


def main():
    rospy.init_node('deploy_probe')
    probe = Probe()
    deadline = time.time() + 60
    while probe.pub.get_num_connections() == 0 and time.time() < deadline:
        time.sleep(0.05)
    if probe.pub.get_num_connections() == 0:
        print(json.dumps({'error': 'the bridge never subscribed to /joint_states'}))
        return 1
    time.sleep(0.5)
    out = {}

    start = time.time()
    probe.good(20)
    time.sleep(0.1)
    out['good'] = probe.since(start)
    with probe.lock:
        out['gates'] = probe.gates

    start = time.time()
    probe.send(position=(float('nan'),))
    probe.send(names=('elbow',))
    probe.send(velocity=())
    time.sleep(0.2)
    out['after_bad'] = probe.since(start)
    start = time.time()
    probe.good(1)
    time.sleep(0.1)
    out['good_after_bad'] = probe.since(start)

    start = time.time()
    time.sleep(1.0)  # longer than the 0.5 s timeout
    out['silence'] = probe.since(start)
    start = time.time()
    probe.good(10)
    time.sleep(0.1)
    out['resumed'] = probe.since(start)

    enable = rospy.ServiceProxy('/tla/robot/enable', SetBool)
    start = time.time()
    out['disable_reply'] = enable(False).message
    time.sleep(0.1)
    out['on_disable'] = probe.since(start)
    start = time.time()
    probe.good(10)
    time.sleep(0.1)
    out['disabled'] = probe.since(start)
    enable(True)
    start = time.time()
    probe.good(10)
    time.sleep(0.1)
    out['enabled_again'] = probe.since(start)

    time.sleep(1.2)  # the next status
    with probe.lock:
        status = probe.status
    out['status'] = None if status is None else {
        'rejected': status.rejected, 'enabled': status.enabled, 'observations': status.observations,
        'commands': status.commands, 'slow_steps': status.slow_steps, 'fast_steps': status.fast_steps,
        'slow_latency_p50': status.slow_latency_p50}
    print(json.dumps(out))
    return 0


if __name__ == '__main__':
    sys.exit(main())
