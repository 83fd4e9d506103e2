#!/usr/bin/env bash
# Installs the Debian 12 packages vibwalk needs. Does nothing when all are present.
# Usage: scripts/setup.sh        (run as root, or with sudo available)
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libbullet-dev libeigen3-dev libtinyxml2-dev nlohmann-json3-dev
  libglfw3-dev libglew-dev libglm-dev libimgui-dev libstb-dev libosmesa6-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev clang-format
  xvfb xauth gnuplot-nox
  pybind11-dev python3-dev python3-numpy python3-pytest python3-cmaes python3-distributed
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
