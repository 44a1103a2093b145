#!/usr/bin/env python3
"""An install space works on its own files: the workspace's build staged into a fresh directory
(DESTDIR=... cmake --install), its executables load its own libraries, its tla_train reads the env
configs and MJCF models installed there, and its campaign reads the installed specs, configs and
paper's numbers, runs a spec with the installed models, records the installed commit, and gives
the report the source tree's campaign gives. No ROS master needed.

  test_install_space.py CMAKE_COMMAND BUILD_DIR [unittest options]
"""
import csv
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.normpath(os.path.join(HERE, '..'))  # src/tla_ros
RESULTS = os.path.normpath(os.path.join(SOURCE, '..', '..', 'results'))
CMAKE, BUILD_DIR = None, None


def install_prefix(build_dir):
    with open(os.path.join(build_dir, 'CMakeCache.txt')) as f:
        for line in f:
            if line.startswith('CMAKE_INSTALL_PREFIX:'):
                return line.split('=', 1)[1].strip()
    raise AssertionError('no CMAKE_INSTALL_PREFIX in %s/CMakeCache.txt' % build_dir)


class InstallSpace(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = os.path.realpath(tempfile.mkdtemp(prefix='tla_install_space_'))
        cls.addClassCleanup(shutil.rmtree, cls.root, ignore_errors=True)
        stage = os.path.join(cls.root, 'stage')
        # Staged under DESTDIR, so that nothing is written to the configured prefix itself (catkin
        # installs its setup files there whatever --prefix says).
        out = subprocess.run([CMAKE, '--install', BUILD_DIR], env=dict(os.environ, DESTDIR=stage),
                             capture_output=True, text=True, timeout=300)
        if out.returncode != 0:
            raise AssertionError('cmake --install failed:\n' + out.stdout + out.stderr)
        cls.prefix = stage + install_prefix(BUILD_DIR)
        devel = os.path.normpath(os.path.join(BUILD_DIR, '..', 'devel'))

        def without_devel(variable):
            return [p for p in os.environ.get(variable, '').split(os.pathsep)
                    if p and not os.path.realpath(p).startswith(devel)]
        cls.env = dict(os.environ)
        cls.env.pop('TLA_MODEL_DIR', None)
        cls.env['LD_LIBRARY_PATH'] = os.pathsep.join([os.path.join(cls.prefix, 'lib')] + without_devel('LD_LIBRARY_PATH'))
        cls.env['PYTHONPATH'] = os.pathsep.join(without_devel('PYTHONPATH'))
        cls.env['PATH'] = os.pathsep.join(p for p in without_devel('PATH')
                                          if not os.path.exists(os.path.join(p, 'tla_train')))
        cls.tla_train = os.path.join(cls.prefix, 'lib', 'tla_core', 'tla_train')
        cls.campaign = os.path.join(cls.prefix, 'lib', 'tla_ros', 'campaign')
        cls.share = os.path.join(cls.prefix, 'share')

    def run_in(self, cwd, command, timeout=300):
        os.makedirs(cwd, exist_ok=True)
        return subprocess.run(command, cwd=cwd, env=self.env, capture_output=True, text=True, timeout=timeout)

    def without_model(self, name):
        """Moves an installed model away until the returned function puts it back."""
        model = os.path.join(self.share, 'tla_core', 'models', name)
        os.rename(model, model + '.kept')
        restore = lambda: os.rename(model + '.kept', model)  # noqa: E731
        self.addCleanup(lambda: os.path.exists(model + '.kept') and restore())
        return model, restore

    def test_executables_load_the_installed_libraries(self):
        for executable in (self.tla_train, os.path.join(self.prefix, 'lib', 'tla_ros', 'sim'),
                           os.path.join(self.prefix, 'lib', 'tla_ros', 'render_episode')):
            out = self.run_in(self.root, ['ldd', executable])
            self.assertEqual(out.returncode, 0, out.stderr)
            libraries = re.findall(r'(libtla_\S+) => (\S+)', out.stdout)
            self.assertTrue(libraries, out.stdout)
            for name, path in libraries:
                self.assertTrue(path.startswith(self.prefix + '/lib/'), '%s: %s from %s' % (executable, name, path))

    def test_tla_train_reads_the_installed_configs_and_models(self):
        out = self.run_in(self.root, [self.tla_train, '--help'])
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn('--config-dir TEXT=' + os.path.join(self.share, 'tla_ros', 'config'), out.stdout)

        command = [self.tla_train, '--env', 'InvertedPendulum-v2', '--algo', 'td3', '--steps', '200']
        model, restore = self.without_model('inverted_pendulum.xml')
        out = self.run_in(self.root, command + ['--run-dir', os.path.join(self.root, 'no_model')])
        self.assertNotEqual(out.returncode, 0)
        self.assertIn('cannot load ' + model, out.stdout + out.stderr)
        restore()

        out = self.run_in(self.root, command + ['--run-dir', os.path.join(self.root, 'run')])
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        self.assertIn('config ' + os.path.join(self.share, 'tla_ros', 'config', 'InvertedPendulum-v2.yaml'), out.stdout)
        self.assertTrue(os.path.exists(os.path.join(self.root, 'run', 'progress.csv')))

    def test_campaign_reads_the_installed_specs_and_configs(self):
        workspace = os.path.join(self.root, 'workspace')
        spec = os.path.join(self.share, 'tla_ros', 'campaigns', 'tier1.yaml')
        out = self.run_in(workspace, [sys.executable, self.campaign, spec, '--dry-run',
                                      '--runs-dir', os.path.join(self.root, 'runs')])
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        # The workspace is the current directory: no results/ there, so every run is still to do.
        self.assertRegex(out.stdout, r'tier1: (\d+) runs, 0 finished, \1 to run')

    def test_campaign_runs_with_the_installed_models_and_records_the_installed_commit(self):
        workspace = os.path.join(self.root, 'running')
        os.makedirs(workspace)
        spec = os.path.join(workspace, 'tiny.yaml')
        with open(spec, 'w') as f:
            f.write('name: tiny\ngroups:\n  - envs: [InvertedPendulum-v2]\n    algos: [td3]\n    seeds: 1\n'
                    '    overrides: {steps: 200}\n')
        command = [sys.executable, self.campaign, spec, '--runs-dir', os.path.join(workspace, 'runs')]
        run_dir = os.path.join(workspace, 'runs', 'InvertedPendulum-v2', 'td3', 'seed0')

        # The campaign's snapshot of tla_train, outside lib/, is pointed at the installed models.
        model, restore = self.without_model('inverted_pendulum.xml')
        out = self.run_in(workspace, command)
        self.assertNotEqual(out.returncode, 0, out.stdout)
        with open(os.path.join(run_dir, 'campaign.log')) as f:
            self.assertIn('cannot load ' + model, f.read())
        restore()

        out = self.run_in(workspace, command)
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        results = os.path.join(workspace, 'results', 'InvertedPendulum-v2', 'td3', 'seed0')
        self.assertTrue(os.path.exists(os.path.join(results, 'final_evaluation.txt')), out.stdout)
        with open(os.path.join(self.share, 'tla_ros', 'commit')) as f:
            installed = f.read().strip()
        self.assertRegex(installed, r'^\S+$')  # git describe at install time, or unknown
        with open(os.path.join(results, 'campaign_history.csv')) as f:
            self.assertEqual({row['commit'] for row in csv.DictReader(f)}, {installed})

    def test_campaign_report_is_the_source_trees(self):
        workspace = os.path.join(self.root, 'report')
        os.makedirs(os.path.join(workspace, 'results'))
        shutil.copytree(os.path.join(RESULTS, 'Pendulum-v1'), os.path.join(workspace, 'results', 'Pendulum-v1'))
        report = [sys.executable, self.campaign, 'report']
        out = self.run_in(workspace, report)
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        with open(os.path.join(workspace, 'docs', 'results.md')) as f:
            installed = f.read()
        source_out = os.path.join(self.root, 'source_docs')
        out = self.run_in(workspace, [sys.executable, os.path.join(SOURCE, 'scripts', 'campaign'), 'report',
                                      '--results-dir', os.path.join(workspace, 'results'),
                                      '--out', os.path.join(source_out, 'results.md'),
                                      '--plots', os.path.join(source_out, 'plots', 'results')])
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        with open(os.path.join(source_out, 'results.md')) as f:
            self.assertEqual(installed, f.read())
        self.assertTrue(os.path.exists(os.path.join(workspace, 'docs', 'plots', 'results', 'Pendulum-v1.png')))

        # The paper's numbers come from the installed copy: a change to it shows in the report.
        paper = os.path.join(self.share, 'tla_ros', 'campaigns', 'paper_results.yaml')
        with open(paper) as f:
            text = f.read()
        self.assertIn('return: -154.92,', text)
        with open(paper, 'w') as f:
            f.write(text.replace('return: -154.92,', 'return: -154.25,', 1))
        self.addCleanup(lambda: open(paper, 'w').write(text))
        out = self.run_in(workspace, report)
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        with open(os.path.join(workspace, 'docs', 'results.md')) as f:
            changed = f.read()
        self.assertRegex(installed, r'\| `tla` \| 0 1 2 3 4 5 6 7 8 9 \| [-0-9.]+ ± [0-9.]+ \| -154\.92 \|')
        self.assertRegex(changed, r'\| `tla` \| 0 1 2 3 4 5 6 7 8 9 \| [-0-9.]+ ± [0-9.]+ \| -154\.25 \|')


if __name__ == '__main__':
    if len(sys.argv) < 3 or not os.path.isdir(sys.argv[2]):
        sys.exit('usage: test_install_space.py CMAKE_COMMAND BUILD_DIR [unittest options]')
    CMAKE, BUILD_DIR = sys.argv.pop(1), sys.argv.pop(1)
    unittest.main()
