#!/usr/bin/env bash
# Installs the Debian 12 packages that iksph needs to build, test and run its examples (as root).
# Skips apt entirely when every package is already installed (IKSPH_FORCE_APT=1 forces it).
set -euo pipefail

packages=(
  cmake g++ make           # toolchain (OpenMP comes with g++)
  libeigen3-dev            # Eigen 3.4, the only dependency of the library
  catch2 libbenchmark-dev  # tests and benchmarks
  clang-format             # formatting (.clang-format)
  python3 python3-numpy python3-matplotlib  # post-processing of the examples
  libtomlplusplus-dev libcli11-dev          # the app: TOML scenes, command line
  python3-vtk9                              # the app's test: VTK's own reader of its VTU files
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 && "${IKSPH_FORCE_APT:-0}" != 1 ]]; then
  echo "install_deps: all packages present (${packages[*]})"
  exit 0
fi
if [[ $(id -u) -ne 0 ]]; then
  echo "install_deps: missing packages: ${missing[*]}; run as root to install them" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends "${packages[@]}"
