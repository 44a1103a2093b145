#!/usr/bin/env python3
"""One run's process in a campaign (scripts/tla_campaign/process.py), with a stand-in for
tla_train: a run that another campaign finished meanwhile is not started again (a resume would
take it back to its last checkpoint), the run stays locked until its history and results are
written, not only while its process runs, a finished TLA run's results carry each layer alone
(campaign layers) or campaign.log says why not, made while the caller polls (a stop gives them up,
and the next start of the finished run makes them), and a run whose campaign ended as it started
does not go on alone. No ROS master needed."""
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts'))
from tla_campaign import process, run_dir as rd  # noqa: E402
from tla_campaign.spec import Run  # noqa: E402

# Writes what tla_train leaves in a run directory that finished, and notes that it ran; with
# --eval-only, the table of the gate it is asked to hold.
FAKE_TLA_TRAIN = '''#!/bin/sh
if [ "$1" = --eval-only ]; then
  echo "$LAYERS_MARK" >> "$2/layers_env"
  printf 'run episodes return (std) decisions fast_steps repeat_%% jerk MMACs length AUC\\n' > "$2/evaluation_gate_${4#eval_gate=}.txt"
  printf 'Pendulum-v1 tla seed 0, gate x 10 -150.0 1.0 40.0 0.0 80.0 0.1 9.0 200.0 nan\\n' >> "$2/evaluation_gate_${4#eval_gate=}.txt"
  exit 0
fi
while [ $# -gt 0 ]; do
  case "$1" in --run-dir|--resume) dir="$2"; shift;; esac
  shift
done
echo ran >> "$dir/ran"
printf 'steps: 10\\nalgo: tla\\n' > "$dir/config.yaml"
printf 'total_steps,return_mean\\n10,1.5\\n' > "$dir/progress.csv"
echo final > "$dir/final_evaluation.txt"
'''


class RunProcessTest(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='campaign_process_test_')
        self.tla_train = os.path.join(self.root, 'tla_train')
        with open(self.tla_train, 'w') as f:
            f.write(FAKE_TLA_TRAIN)
        os.chmod(self.tla_train, 0o755)
        config = os.path.join(self.root, 'Pendulum-v1.yaml')
        with open(config, 'w') as f:
            f.write('steps: 10\n')
        self.run = Run('Pendulum-v1', 'tla', 0, config, None, {})
        self.run_dir = os.path.join(self.root, 'runs', self.run.name)
        self.results_dir = os.path.join(self.root, 'results', self.run.name)

    def tearDown(self):
        shutil.rmtree(self.root)

    def start(self):
        # the environment the campaign gives its binary, which the layers' evaluations must get too
        env = dict(os.environ, LAYERS_MARK='snapshot env')
        return process.RunProcess.start(self.run, self.run_dir, self.results_dir, self.tla_train, env,
                                        'abc123', 'local', one_thread=True)

    def edit_stand_in(self, old, new):
        """The stand-in tla_train with one line of its script changed."""
        with open(self.tla_train) as f:
            script = f.read()
        self.assertIn(old, script)
        with open(self.tla_train, 'w') as f:
            f.write(script.replace(old, new))

    def history(self):
        with open(os.path.join(self.run_dir, rd.HISTORY)) as f:
            return list(csv.DictReader(f))

    def test_run_is_locked_until_its_history_and_results_are_written(self):
        run = self.start()
        run.popen.wait()
        # Its process has ended, but the campaign has not yet written what it ended with.
        self.assertIsNone(rd.take_lock(self.run_dir), 'another campaign could take the run before it said how it ended')
        self.assertIsNone(self.start())
        self.assertTrue(run.wait())
        lock = rd.take_lock(self.run_dir)
        self.assertIsNotNone(lock, 'the lock outlived the run')
        os.close(lock)
        self.assertEqual([row['exit_status'] for row in self.history()], ['0'])
        self.assertTrue(rd.finished(self.results_dir))

    def test_a_finished_tla_run_has_each_layer_alone_in_its_results(self):
        run = self.start()
        self.assertTrue(run.wait())
        for gate in ('open', 'closed'):
            with open(os.path.join(self.results_dir, 'evaluation_gate_%s.txt' % gate)) as f:
                self.assertIn('-150.0', f.read())
        with open(os.path.join(self.run_dir, 'layers_env')) as f:
            self.assertEqual(f.read(), 'snapshot env\nsnapshot env\n')

    def test_a_run_of_another_algorithm_has_no_layers(self):
        self.run = Run('Pendulum-v1', 'td3', 0, self.run.config, None, {})
        self.run_dir = os.path.join(self.root, 'runs', self.run.name)
        run = self.start()
        self.assertTrue(run.wait())
        self.assertFalse(os.path.exists(os.path.join(self.run_dir, 'layers_env')))

    def test_any_error_of_the_layers_leaves_the_run_finished(self):
        # a config.yaml that is not YAML, read after the run ended: not a LayersError
        self.edit_stand_in('echo final >', 'echo "algo: [" > "$dir/config.yaml"\necho final >')
        run = self.start()
        self.assertTrue(run.wait())
        self.assertTrue(rd.finished(self.results_dir))
        lock = rd.take_lock(self.run_dir)
        self.assertIsNotNone(lock, 'the lock outlived the run')
        os.close(lock)
        with open(os.path.join(self.run_dir, 'campaign.log')) as f:
            self.assertIn('# campaign layers: ', f.read())

    def test_layers_that_cannot_be_evaluated_leave_the_run_finished_and_say_why(self):
        self.edit_stand_in('if [ "$1" = --eval-only ]; then', 'if [ "$1" = --eval-only ]; then\n  exit 4')
        run = self.start()
        self.assertTrue(run.wait())
        self.assertTrue(rd.finished(self.results_dir))
        self.assertFalse(os.path.exists(os.path.join(self.results_dir, 'evaluation_gate_open.txt')))
        with open(os.path.join(self.run_dir, 'campaign.log')) as f:
            self.assertIn('# campaign layers: %s: tla_train --eval-only with eval_gate=open failed (exit 4)'
                          % self.run_dir, f.read())

    def test_a_run_finished_meanwhile_is_not_started_again(self):
        first = self.start()
        self.assertTrue(first.wait())
        with open(os.path.join(self.results_dir, 'progress.csv'), 'w') as f:
            f.write('stale copy\n')
        # A campaign that found the run unfinished at its start, before the first one ended.
        self.assertIs(self.start(), process.ALREADY_FINISHED)
        with open(os.path.join(self.run_dir, 'ran')) as f:
            self.assertEqual(f.read(), 'ran\n', 'tla_train ran a second time')
        self.assertEqual(len(self.history()), 1)
        with open(os.path.join(self.results_dir, 'progress.csv')) as f:
            self.assertEqual(f.read(), 'total_steps,return_mean\n10,1.5\n', 'the results were not copied again')
        lock = rd.take_lock(self.run_dir)
        self.assertIsNotNone(lock, 'the lock was kept')
        os.close(lock)

    def test_a_campaign_killed_after_the_run_finished_leaves_its_row_killed_and_its_layers_to_the_next(self):
        first = self.start()
        first.popen.wait()  # the run has finished; its campaign is killed before it said so
        os.close(first.lock)
        first.log.close()
        second = self.start()
        self.assertIsNotNone(second)
        self.assertIsNone(second.popen, 'tla_train trained the run again')
        self.assertEqual([row['exit_status'] for row in self.history()], [rd.KILLED])
        self.assertEqual([row['exit_status'] for row in rd.read_history(self.results_dir)], [rd.KILLED])
        self.assertTrue(second.wait())
        self.assertEqual(second.steps_this_time(), 0)
        with open(os.path.join(self.run_dir, 'ran')) as f:
            self.assertEqual(f.read(), 'ran\n')
        for table in rd.LAYER_TABLES:
            self.assertTrue(os.path.exists(os.path.join(self.results_dir, table)), table)
        self.assertIs(self.start(), process.ALREADY_FINISHED)  # now that it has its layers

    def hold_evaluations(self):
        """The stand-in's evaluations wait until the test lets them go (a file named go)."""
        self.go = os.path.join(self.root, 'go')
        self.edit_stand_in('if [ "$1" = --eval-only ]; then',
                           'if [ "$1" = --eval-only ]; then\n  while [ ! -e %s ]; do sleep 0.05; done' % self.go)

    def test_the_layers_are_evaluated_while_the_campaign_goes_on(self):
        self.hold_evaluations()
        run = self.start()
        run.popen.wait()
        self.assertIsNone(run.poll())  # the run has ended, its layers are being evaluated
        self.assertTrue(run.evaluating_layers())
        self.assertEqual(run.steps(), (10, 0))  # the stand-in logs no step
        self.assertTrue(rd.finished(self.results_dir), 'the results wait for the layers')
        for _ in range(10):
            self.assertIsNone(run.poll())
        self.assertIsNone(rd.take_lock(self.run_dir), 'the run was released before its layers were made')
        open(self.go, 'w').close()
        self.assertTrue(run.wait())
        self.assertFalse(run.evaluating_layers())
        for table in rd.LAYER_TABLES:
            self.assertTrue(os.path.exists(os.path.join(self.results_dir, table)), table)
        with open(os.path.join(self.run_dir, 'campaign.log')) as f:
            self.assertIn('# campaign layers: %s --eval-only %s --set eval_gate=closed' % (
                self.tla_train, self.run_dir), f.read())

    def test_a_stop_gives_up_the_layers_and_the_next_campaign_makes_them(self):
        self.hold_evaluations()
        run = self.start()
        run.popen.wait()
        self.assertIsNone(run.poll())
        run.stop()
        self.assertTrue(run.wait(), 'the run finished; a stop in its layers does not undo that')
        self.assertTrue(rd.finished(self.results_dir))
        self.assertFalse(os.path.exists(os.path.join(self.results_dir, rd.LAYER_TABLES[0])))
        with open(os.path.join(self.run_dir, 'campaign.log')) as f:
            self.assertIn("# campaign layers: given up at the campaign's stop", f.read())
        open(self.go, 'w').close()
        self.assertTrue(self.start().wait())
        for table in rd.LAYER_TABLES:
            self.assertTrue(os.path.exists(os.path.join(self.results_dir, table)), table)

    def test_a_stop_before_the_run_ends_leaves_no_layers_started(self):
        self.edit_stand_in('echo ran >>', 'exec sleep 30\necho ran >>')
        run = self.start()
        self.assertIsNone(run.poll())
        run.stop()
        self.assertFalse(run.wait())
        self.assertFalse(os.path.exists(os.path.join(self.run_dir, 'layers_env')))
        self.assertEqual([row['exit_status'] for row in self.history()], ['-15'])

    def test_a_stop_as_the_run_ends_starts_no_evaluation(self):
        run = self.start()
        run.popen.wait()  # the run has finished; the stop comes before the campaign polls it
        run.stop()
        self.assertTrue(run.wait())
        self.assertFalse(os.path.exists(os.path.join(self.run_dir, 'layers_env')), 'an evaluation was started')
        with open(os.path.join(self.run_dir, 'campaign.log')) as f:
            self.assertNotIn('# campaign layers:', f.read())
        self.assertTrue(rd.finished(self.results_dir))

    def test_an_evaluation_that_hangs_is_stopped_and_the_run_stays_finished(self):
        self.hold_evaluations()
        run = self.start()
        run.popen.wait()
        self.assertIsNone(run.poll())
        run.layer_evaluation.timeout = 0.3
        self.assertTrue(run.wait())
        with open(os.path.join(self.run_dir, 'campaign.log')) as f:
            self.assertIn('eval_gate=open took more than 0.3 s; stopped', f.read())
        self.assertFalse(os.path.exists(os.path.join(self.results_dir, rd.LAYER_TABLES[0])))

    def test_a_process_that_fails_releases_the_lock(self):
        with open(self.tla_train, 'w') as f:
            f.write('#!/bin/sh\nexit 3\n')
        run = self.start()
        self.assertFalse(run.wait())
        self.assertEqual([row['exit_status'] for row in self.history()], ['3'])
        self.assertFalse(os.path.exists(self.results_dir))
        lock = rd.take_lock(self.run_dir)
        self.assertIsNotNone(lock)
        os.close(lock)


class EndWith(unittest.TestCase):
    def test_a_process_whose_campaign_has_gone_does_not_start(self):
        self.assertEqual(subprocess.Popen(['sh', '-c', 'exit 0'], preexec_fn=process.end_with(os.getpid())).wait(), 0)
        # As if the campaign had ended between the fork and the death signal's setting: the
        # process's parent is not the campaign it was started for.
        gone = subprocess.Popen(['true'])
        gone.wait()
        self.assertEqual(subprocess.Popen(['sh', '-c', 'exit 0'], preexec_fn=process.end_with(gone.pid)).wait(), 1)


if __name__ == '__main__':
    unittest.main()
