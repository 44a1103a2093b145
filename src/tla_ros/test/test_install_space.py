#!/usr/bin/env python3
"""An install space works on its own files: the workspace's build installed into a fresh prefix
(cmake --install), its tla_train reads the env configs and MJCF models installed there, and its
campaign reads the installed specs, configs and paper's numbers and gives the report the source
tree's campaign gives. No ROS master needed.

  test_install_space.py BUILD_DIR [unittest options]
"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.normpath(os.path.join(HERE, '..'))  # src/tla_ros
RESULTS = os.path.normpath(os.path.join(SOURCE, '..', '..', 'results'))
BUILD_DIR = None


class InstallSpace(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = tempfile.mkdtemp(prefix='tla_install_space_')
        cls.prefix = os.path.join(cls.root, 'prefix')
        out = subprocess.run(['cmake', '--install', BUILD_DIR, '--prefix', cls.prefix],
                             capture_output=True, text=True, timeout=300)
        if out.returncode != 0:
            raise AssertionError('cmake --install failed:\n' + out.stdout + out.stderr)
        cls.env = dict(os.environ)
        cls.env.pop('TLA_MODEL_DIR', None)
        # The installed library, not the devel space's that the test environment points to.
        cls.env['LD_LIBRARY_PATH'] = os.pathsep.join(
            [os.path.join(cls.prefix, 'lib')] + [p for p in cls.env.get('LD_LIBRARY_PATH', '').split(os.pathsep) if p])
        cls.env['PATH'] = os.pathsep.join(p for p in cls.env.get('PATH', '').split(os.pathsep)
                                          if not os.path.exists(os.path.join(p, 'tla_train')))
        cls.tla_train = os.path.join(cls.prefix, 'lib', 'tla_core', 'tla_train')
        cls.campaign = os.path.join(cls.prefix, 'lib', 'tla_ros', 'campaign')

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.root, ignore_errors=True)

    def run_in(self, cwd, command, timeout=300):
        os.makedirs(cwd, exist_ok=True)
        return subprocess.run(command, cwd=cwd, env=self.env, capture_output=True, text=True, timeout=timeout)

    def test_tla_train_reads_the_installed_configs_and_models(self):
        share = os.path.join(self.prefix, 'share')
        out = self.run_in(self.root, [self.tla_train, '--help'])
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn('--config-dir TEXT=' + os.path.join(share, 'tla_ros', 'config'), out.stdout)

        # Without its installed model, the run names the installed path it looked in.
        model = os.path.join(share, 'tla_core', 'models', 'inverted_pendulum.xml')
        kept = model + '.kept'
        os.rename(model, kept)
        try:
            command = [self.tla_train, '--env', 'InvertedPendulum-v2', '--algo', 'td3', '--steps', '200']
            out = self.run_in(self.root, command + ['--run-dir', os.path.join(self.root, 'no_model')])
            self.assertNotEqual(out.returncode, 0)
            self.assertIn('cannot load ' + model, out.stdout + out.stderr)
        finally:
            os.rename(kept, model)

        out = self.run_in(self.root, command + ['--run-dir', os.path.join(self.root, 'run')])
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        self.assertIn('config ' + os.path.join(share, 'tla_ros', 'config', 'InvertedPendulum-v2.yaml'), out.stdout)
        self.assertTrue(os.path.exists(os.path.join(self.root, 'run', 'progress.csv')))

    def test_campaign_reads_the_installed_specs_and_configs(self):
        workspace = os.path.join(self.root, 'workspace')
        spec = os.path.join(self.prefix, 'share', 'tla_ros', 'campaigns', 'tier1.yaml')
        out = self.run_in(workspace, [sys.executable, self.campaign, spec, '--dry-run',
                                      '--runs-dir', os.path.join(self.root, 'runs')])
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        # The workspace is the current directory: no results/ there, so every run is still to do.
        self.assertIn('tier1: 120 runs, 0 finished, 120 to run', out.stdout)
        out = self.run_in(workspace, [sys.executable, self.campaign, '--help'])
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn('install space', out.stdout)

    def test_campaign_report_is_the_source_trees(self):
        workspace = os.path.join(self.root, 'report')
        os.makedirs(os.path.join(workspace, 'results'))
        shutil.copytree(os.path.join(RESULTS, 'Pendulum-v1'), os.path.join(workspace, 'results', 'Pendulum-v1'))
        out = self.run_in(workspace, [sys.executable, self.campaign, 'report'])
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
        # The paper's mean beside ours, from the installed paper_results.yaml.
        self.assertRegex(installed, r'\| `tla` \| 0 1 2 3 4 5 6 7 8 9 \| [-0-9.]+ ± [0-9.]+ \| -154\.92 \|')
        self.assertTrue(os.path.exists(os.path.join(workspace, 'docs', 'plots', 'results', 'Pendulum-v1.png')))


if __name__ == '__main__':
    if len(sys.argv) < 2 or not os.path.isdir(sys.argv[1]):
        sys.exit('usage: test_install_space.py BUILD_DIR [unittest options]')
    BUILD_DIR = sys.argv.pop(1)
    unittest.main()
