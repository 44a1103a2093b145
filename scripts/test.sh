#!/usr/bin/env bash
# Installs what is missing, builds the workspace and its tests, and runs every gtest and rostest.
set -euo pipefail
here="$(dirname "${BASH_SOURCE[0]}")"
"$here/install.sh" tests
"$here/build.sh" tests
source "$here/env.sh"
# catkin's setup scripts read unset variables
set +u
source "$workspace_root/devel/setup.bash"
set -u
cd "$workspace_root/build"
ctest --output-on-failure
