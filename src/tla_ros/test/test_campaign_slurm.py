#!/usr/bin/env python3
"""campaign --backend slurm on a single-node Slurm (a controller, a node daemon and munge, all
started here in a temporary directory): a two-run spec submitted as a job array finishes, its
small files reach the results directory, and they are the same bits as the local backend's; a job
array cancelled after a run's first checkpoint and submitted again goes on from that checkpoint
and ends on the same files. Where Slurm cannot start (not installed, not root, the daemons do not
come up), the test is skipped with a message saying why. No ROS master needed."""
import filecmp
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts', 'campaign')
SPEC = '''name: slurm_test
groups:
  - envs: [Gridworld-Slalom]
    algos: [tla_tabular]
    seeds: 1
    overrides: {steps: 6000, eval_frequency: 1000}
  - envs: [Pendulum-v1]
    algos: [tla]
    seeds: [3]
    overrides: {steps: 3000, start_steps: 300, eval_frequency: 500, eval_episodes: 2, hidden: [64, 64], batch_size: 64}
'''
RUNS = ['Gridworld-Slalom/tla_tabular/seed0', 'Pendulum-v1/tla/seed3']
FILES = ['config.yaml', 'progress.csv', 'final_evaluation.txt', 'episodes.csv']
DAEMONS = ['munged', 'mungekey', 'slurmctld', 'slurmd', 'sbatch', 'squeue', 'scancel', 'sinfo', 'scontrol']


def free_port():
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


class SingleNodeSlurm:
    """munged, slurmctld and slurmd with their state, sockets and logs under root."""

    def __init__(self, root):
        self.root = root
        for name in ('run', 'log', 'lib', 'state', 'spool'):
            os.makedirs(os.path.join(root, name), mode=0o755)
        os.chmod(root, 0o755)  # munged refuses directories that others can write
        self.socket = os.path.join(root, 'run', 'munge.sock')
        self.conf = os.path.join(root, 'slurm.conf')
        self.env = dict(os.environ, SLURM_CONF=self.conf)
        self.started = []

    def log(self, name):
        path = os.path.join(self.root, 'log', name)
        if not os.path.exists(path):
            return '(no log)'
        with open(path) as f:
            return f.read()[-2000:]

    def start(self):
        """None when the cluster is up, else why it is not."""
        key = os.path.join(self.root, 'munge.key')
        subprocess.run(['mungekey', '-c', '-k', key], check=True, capture_output=True)
        done = subprocess.run(['munged', '-f', '--key-file=' + key, '--socket=' + self.socket,
                               '--pid-file=' + os.path.join(self.root, 'run', 'munged.pid'),
                               '--seed-file=' + os.path.join(self.root, 'lib', 'munged.seed'),
                               '--log-file=' + os.path.join(self.root, 'log', 'munged.log')],
                              capture_output=True, text=True)
        if done.returncode != 0:
            return 'munged did not start: ' + done.stderr.strip()
        self.started.append('munged')
        host = socket.gethostname().split('.')[0]
        with open(self.conf, 'w') as f:
            f.write('\n'.join([
                'ClusterName=tlatest', 'SlurmctldHost=%s(127.0.0.1)' % host,
                'SlurmctldPort=%d' % free_port(), 'SlurmdPort=%d' % free_port(),
                'AuthType=auth/munge', 'CredType=cred/munge', 'AuthInfo=socket=' + self.socket,
                'SlurmUser=root', 'SlurmdUser=root',
                'StateSaveLocation=' + os.path.join(self.root, 'state'),
                'SlurmdSpoolDir=' + os.path.join(self.root, 'spool'),
                'SlurmctldPidFile=' + os.path.join(self.root, 'run', 'slurmctld.pid'),
                'SlurmdPidFile=' + os.path.join(self.root, 'run', 'slurmd.pid'),
                'SlurmctldLogFile=' + os.path.join(self.root, 'log', 'slurmctld.log'),
                'SlurmdLogFile=' + os.path.join(self.root, 'log', 'slurmd.log'),
                'ProctrackType=proctrack/linuxproc', 'TaskPlugin=task/none', 'SwitchType=switch/none',
                'SelectType=select/cons_tres', 'SelectTypeParameters=CR_CPU', 'SchedulerType=sched/backfill',
                'JobCompType=jobcomp/none', 'AccountingStorageType=accounting_storage/none', 'MpiDefault=none',
                'ReturnToService=2',
                'NodeName=%s NodeAddr=127.0.0.1 CPUs=%d State=UNKNOWN' % (host, os.cpu_count() or 1),
                'PartitionName=test Nodes=%s Default=YES MaxTime=INFINITE State=UP' % host, '']))
        for daemon in ('slurmctld', 'slurmd'):
            done = subprocess.run([daemon, '-f', self.conf], capture_output=True, text=True, env=self.env)
            if done.returncode != 0:
                return '%s did not start: %s %s' % (daemon, done.stderr.strip(), self.log(daemon + '.log'))
            self.started.append(daemon)
        deadline = time.time() + 60
        while time.time() < deadline:
            out = subprocess.run(['sinfo', '-h', '-o', '%T'], capture_output=True, text=True, env=self.env).stdout
            if out.strip() == 'idle':
                return None
            time.sleep(0.5)
        return 'the node did not become idle in 60 s: %s' % self.log('slurmctld.log')

    def stop(self):
        if 'slurmctld' in self.started:
            subprocess.run(['scontrol', 'shutdown'], capture_output=True, env=self.env)
            time.sleep(1.0)
        for name in ('slurmd', 'slurmctld', 'munged'):
            pid_file = os.path.join(self.root, 'run', name + '.pid')
            try:
                with open(pid_file) as f:
                    os.kill(int(f.read().strip()), 15)
            except (OSError, ValueError):
                pass


class SlurmCampaign(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        missing = [d for d in DAEMONS if not shutil.which(d) and not os.path.exists('/usr/sbin/' + d)]
        if missing:
            raise unittest.SkipTest('Slurm cannot start here: %s not installed (scripts/install.sh tests '
                                    'installs slurmctld, slurmd, slurm-client and munge)' % ', '.join(missing))
        if os.geteuid() != 0:
            raise unittest.SkipTest('Slurm cannot start here: its daemons run jobs as other users, which needs root')
        os.environ['PATH'] = os.environ['PATH'] + ':/usr/sbin'
        cls.root = tempfile.mkdtemp(prefix='tla_campaign_slurm_test_')
        cls.slurm = SingleNodeSlurm(os.path.join(cls.root, 'slurm'))
        why = cls.slurm.start()
        if why:
            cls.slurm.stop()
            raise unittest.SkipTest('Slurm cannot start here: ' + why)
        cls.spec = os.path.join(cls.root, 'spec.yaml')
        with open(cls.spec, 'w') as f:
            f.write(SPEC)

    @classmethod
    def tearDownClass(cls):
        cls.slurm.stop()
        shutil.rmtree(cls.root, ignore_errors=True)

    def campaign(self, name, *extra, wait=True):
        command = [sys.executable, SCRIPT, self.spec, '--runs-dir', os.path.join(self.root, name, 'runs'),
                   '--results-dir', os.path.join(self.root, name, 'results')] + list(extra)
        done = subprocess.run(command, capture_output=True, text=True, timeout=900, env=self.slurm.env)
        return done.returncode, done.stdout + done.stderr

    def slurm_campaign(self, name, *extra):
        return self.campaign(name, '--backend', 'slurm', '--cpus-per-task', '1', *extra)

    def assertSameResults(self, a, b):
        for run in RUNS:
            for name in FILES:
                first = os.path.join(self.root, a, 'results', run, name)
                second = os.path.join(self.root, b, 'results', run, name)
                self.assertTrue(os.path.exists(second), second)
                self.assertTrue(filecmp.cmp(first, second, shallow=False), '%s/%s differs' % (run, name))

    def test_a_job_array_runs_the_spec(self):
        status, out = self.campaign('local')
        self.assertEqual(status, 0, out)
        status, out = self.slurm_campaign('array', '--wait')
        self.assertEqual(status, 0, out + self.slurm.log('slurmctld.log'))
        self.assertIn('submitted 2 runs as Slurm job array', out)
        self.assertIn('2 of 2 runs done', out)
        self.assertSameResults('local', 'array')
        with open(os.path.join(self.root, 'array', 'results', RUNS[1], 'campaign_history.csv')) as f:
            self.assertTrue(f.read().strip().split('\n')[1].endswith(',slurm'))
        status, out = self.slurm_campaign('array', '--wait')
        self.assertEqual(status, 0, out)
        self.assertIn('0 to run', out)

    def test_a_cancelled_array_goes_on_from_its_checkpoints(self):
        status, out = self.campaign('local_again')
        self.assertEqual(status, 0, out)
        status, out = self.slurm_campaign('cancelled')
        self.assertEqual(status, 0, out)
        job = out.split('Slurm job array ')[1].split()[0]
        checkpoint = os.path.join(self.root, 'cancelled', 'runs', RUNS[1], 'resume', 'step_1000', 'MANIFEST')
        deadline = time.time() + 300
        while not os.path.exists(checkpoint) and time.time() < deadline:
            time.sleep(0.05)
        self.assertTrue(os.path.exists(checkpoint), 'the Pendulum run made no checkpoint')
        subprocess.run(['scancel', job], check=True, env=self.slurm.env)
        deadline = time.time() + 60
        while subprocess.run(['squeue', '-h', '-j', job], capture_output=True, text=True,
                             env=self.slurm.env).stdout.strip() and time.time() < deadline:
            time.sleep(0.2)
        run_dir = os.path.join(self.root, 'cancelled', 'runs', RUNS[1])
        self.assertFalse(os.path.exists(os.path.join(run_dir, 'final_evaluation.txt')), 'the run ended before scancel')
        status, out = self.slurm_campaign('cancelled', '--wait')
        self.assertEqual(status, 0, out)
        with open(os.path.join(run_dir, 'campaign_history.csv')) as f:
            rows = f.read().strip().split('\n')[1:]
        self.assertGreaterEqual(int(rows[-1].split(',')[3]), 1000, 'the second task did not resume: %s' % rows)
        self.assertSameResults('local_again', 'cancelled')


if __name__ == '__main__':
    unittest.main()
