"""roslaunch from the campaign's commands (spot-check, gates): each launch with a ROS master of its
own on a free port, so that a roscore the user runs, or another launch, is left alone; and its
stop, as Ctrl-C stops it (its nodes shut down and close their bags), then, past a grace time or
at a second interrupt, a kill of roslaunch and of every process still running against that master
(roslaunch starts each node in a session of its own, so they are found by their ROS_MASTER_URI)."""
import os
import signal
import socket
import subprocess


def free_port():
    with socket.socket() as s:
        s.bind(('localhost', 0))
        return s.getsockname()[1]


def processes_of(port):
    """The pids of processes here whose ROS_MASTER_URI is the master on this port."""
    wanted = b'\0ROS_MASTER_URI=http://localhost:%d\0' % port
    pids = []
    for entry in os.listdir('/proc'):
        if not entry.isdigit():
            continue
        try:
            with open('/proc/%s/environ' % entry, 'rb') as f:
                if wanted in b'\0' + f.read() + b'\0':
                    pids.append(int(entry))
        except OSError:  # gone, or another user's
            continue
    return pids


class Launch:
    """One roslaunch of package's launch_file with launch_args, its output to the file log."""

    def __init__(self, package, launch_file, launch_args, log):
        self.port = free_port()
        env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % self.port)
        # a session of its own: a Ctrl-C at the terminal reaches this process, which stops the launch
        self.process = subprocess.Popen(['roslaunch', '-p', str(self.port), package, launch_file] + list(launch_args),
                                        stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)

    def poll(self):
        return self.process.poll()

    def wait(self, timeout=None):
        return self.process.wait(timeout=timeout)

    @property
    def returncode(self):
        return self.process.returncode

    def stop(self, seconds=30):
        """SIGINT (roslaunch's Ctrl-C), then SIGKILL for what is left after `seconds` or at an
        interrupt meanwhile (which is raised again once the launch is down)."""
        try:
            if self.process.poll() is None:
                self.process.send_signal(signal.SIGINT)
                self.process.wait(timeout=seconds)
        except subprocess.TimeoutExpired:
            pass
        finally:
            if self.process.poll() is None:
                self.process.kill()
                self.process.wait()
            for pid in processes_of(self.port):
                try:
                    os.kill(pid, signal.SIGKILL)
                except OSError:
                    pass
