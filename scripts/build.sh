#!/usr/bin/env bash
# Builds the catkin workspace (Release, warnings on) with two jobs; pass "tests" to also build the
# test programs.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$workspace_root"
catkin_make -j2 -DCMAKE_BUILD_TYPE=Release
if [ "${1:-}" = "tests" ]; then
  catkin_make -j2 tests
fi
