"""Where the campaign's files are. Run from the source tree (src/tla_ros/scripts, through the devel
space's relay), the package is src/tla_ros and the workspace, whose results/ and docs/ it writes by
default, is the checkout. Run from an install space (<prefix>/lib/tla_ros), the package's files are
in <prefix>/share/tla_ros and the workspace is the current directory."""
import os
import shutil

HERE = os.path.dirname(os.path.realpath(__file__))
SCRIPTS = os.path.dirname(HERE)  # campaign, plot_run, gate_values, ...
_SOURCE_PACKAGE = os.path.dirname(SCRIPTS)
FROM_SOURCE = os.path.exists(os.path.join(_SOURCE_PACKAGE, 'package.xml'))
PACKAGE = _SOURCE_PACKAGE if FROM_SOURCE else os.path.join(os.path.dirname(_SOURCE_PACKAGE), 'share', 'tla_ros')
CONFIG_DIR = os.path.join(PACKAGE, 'config')
PAPER = os.path.join(PACKAGE, 'campaigns', 'paper_results.yaml')
# The installed MJCF models, for a campaign's snapshot of tla_train (which, outside lib/, reads the
# source tree's; a TLA_MODEL_DIR already set wins): None from the source tree.
MODELS_DIR = None if FROM_SOURCE else os.path.join(os.path.dirname(PACKAGE), 'tla_core', 'models')


def workspace():
    return os.path.dirname(os.path.dirname(_SOURCE_PACKAGE)) if FROM_SOURCE else os.getcwd()


def commit(commit_of):
    """The commit of the code this campaign runs: the checkout's (commit_of, git describe), or the
    one the install recorded (share/tla_ros/commit)."""
    if FROM_SOURCE:
        return commit_of(SCRIPTS)
    try:
        with open(os.path.join(PACKAGE, 'commit')) as f:
            return f.read().strip() or 'unknown'
    except OSError:
        return 'unknown'


def default_tla_train():
    """tla_train on PATH, else the workspace's build of it (devel space) or the one installed beside
    this package (<prefix>/lib/tla_core)."""
    if FROM_SOURCE:
        built = os.path.join(workspace(), 'devel', 'lib', 'tla_core', 'tla_train')
    else:
        built = os.path.join(os.path.dirname(SCRIPTS), 'tla_core', 'tla_train')
    return shutil.which('tla_train') or built
