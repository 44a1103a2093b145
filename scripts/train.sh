#!/usr/bin/env bash
# The main job: installs what is missing, builds, and trains through the ROS node graph.
#   scripts/train.sh                      TLA on Pendulum-v1, seed 0 (the paper's settings)
#   scripts/train.sh seed:=1 record:=true any train.launch argument
# Prints the final evaluation table and where the run directory is.
set -euo pipefail
here="$(dirname "${BASH_SOURCE[0]}")"
case "${1:-}" in
  -h|--help)
    sed -n '2,5p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    echo "train.launch arguments, the common ones: env algo seed steps record overrides config_file run_dir"
    echo "(all of them, with their defaults: roslaunch --ros-args tla_ros train.launch)"
    exit 0 ;;
esac
"$here/install.sh"
"$here/build.sh"
source "$here/env.sh"
# catkin's setup scripts read unset variables
set +u
source "$workspace_root/devel/setup.bash"
set -u

env_name=Pendulum-v1 algo=tla seed=0 run_dir=""
for arg in "$@"; do
  case "$arg" in
    env:=*) env_name="${arg#env:=}" ;;
    algo:=*) algo="${arg#algo:=}" ;;
    seed:=*) seed="${arg#seed:=}" ;;
    run_dir:=*) run_dir="${arg#run_dir:=}" ;;
  esac
done
run_dir="${run_dir:-$HOME/.ros/tla_runs/${env_name}-${algo}-seed${seed}}"

# roslaunch starts a master when none is running; the learner ends the launch when the run is done.
roslaunch tla_ros train.launch run_dir:="$run_dir" "$@" || true
if [ ! -f "$run_dir/final_evaluation.txt" ]; then
  echo "train.sh: the run did not finish: no $run_dir/final_evaluation.txt" >&2
  exit 1
fi
echo
echo "Final evaluation ($run_dir):"
cat "$run_dir/final_evaluation.txt"
