#!/usr/bin/env bash
# Installs the Debian packages the workspace needs to build, run and test.
# Idempotent: it installs only what is missing, so a second run does nothing.
#   install.sh         what the workspace needs to build and run
#   install.sh tests   that, and what only the tests use (a single-node Slurm for the campaign's
#                      Slurm backend)
set -euo pipefail

packages=(
  build-essential cmake
  ros-core-dev rosbash python3-rostest python3-rosbag librosbag-dev
  libsensor-msgs-dev libstd-srvs-dev python3-sensor-msgs python3-std-srvs
  libnodelet-dev libnodeletlib-dev libnodeletlib-tools pluginlib-dev
  libgtest-dev libbenchmark-dev libeigen3-dev libopenblas-dev libopenblas0-pthread
  libyaml-cpp-dev libcli11-dev libssl-dev zlib1g-dev libdnnl-dev
  libmujoco-dev libqhull-dev libgl-dev libbox2d-dev libosmesa6-dev ffmpeg
  python3-numpy python3-matplotlib python3-torch
)
if [ "${1:-}" = tests ]; then
  packages+=(slurmctld slurmd slurm-client munge)
elif [ -n "${1:-}" ]; then
  echo "install.sh: unknown argument '$1'; expected nothing or 'tests'" >&2
  exit 2
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install.sh: all ${#packages[@]} packages are installed"
  exit 0
fi

echo "install.sh: installing ${#missing[@]} missing packages: ${missing[*]}"
as_root=()
if [ "$(id -u)" -ne 0 ]; then
  as_root=(sudo)
fi
"${as_root[@]}" apt-get update
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
