"""roslaunch from the campaign's commands (spot-check, gates): each launch with a ROS master of its
own on a free port, so that a roscore the user runs, or another launch, is left alone; and its
stop, as Ctrl-C stops it (its nodes shut down and close their bags), then a kill."""
import os
import socket
import subprocess


def free_port():
    with socket.socket() as s:
        s.bind(('localhost', 0))
        return s.getsockname()[1]


def start(package, launch_file, launch_args, log):
    """roslaunch -p <free port> package launch_file launch_args..., its output to the file log."""
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port)
    return subprocess.Popen(['roslaunch', '-p', str(port), package, launch_file] + list(launch_args), stdout=log,
                            stderr=subprocess.STDOUT, env=env)


def stop(process, seconds=30):
    """SIGINT (roslaunch's Ctrl-C), then SIGKILL if it has not ended within seconds."""
    if process.poll() is not None:
        return
    process.send_signal(2)
    try:
        process.wait(timeout=seconds)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait()
