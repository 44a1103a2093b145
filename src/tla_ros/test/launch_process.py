"""Test support for the tests that start roslaunch themselves: a free master port, and the end
of a launch started in a session of its own, with no node left behind holding its output."""
import os
import re
import signal
import socket
import subprocess

ANSI = re.compile(r'\x1b\[[0-9;]*m|\x1b\][^\x07]*\x07')


def free_port():
    with socket.socket() as s:
        s.bind(('localhost', 0))
        return s.getsockname()[1]


def plain(text):
    """The output without its colour codes."""
    return ANSI.sub('', text)


def finish(proc, seconds):
    """(exit code, output) of a Popen started with start_new_session=True and stdout piped; the
    code is None when it had not ended after `seconds`: then Ctrl-C, and at last SIGKILL, go to
    its whole session."""
    try:
        out, _ = proc.communicate(timeout=seconds)
        return proc.returncode, plain(out or '')
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGINT)
        try:
            out, _ = proc.communicate(timeout=20)
        except subprocess.TimeoutExpired as late:
            # roslaunch's nodes have sessions of their own: one left over may hold the output open.
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            out = late.stdout or ''
            if isinstance(out, bytes):
                out = out.decode(errors='replace')
        return None, plain(out or '')


def stop(proc):
    """Ends a launch started as finish() wants, if it is still running (a test's cleanup)."""
    if proc.poll() is None:
        finish(proc, 0)
