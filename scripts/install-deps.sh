#!/usr/bin/env bash
# Installs the Debian 12 packages blastsph needs to build, test and post-process.
# Idempotent: packages already present are left alone; apt runs only when one is missing.
set -euo pipefail

packages=(
  build-essential cmake git
  # solver libraries
  libeigen3-dev libtomlplusplus-dev libcli11-dev libfmt-dev libspdlog-dev nlohmann-json3-dev
  # VTK comes from ParaView's own copy (libvtk9-dev's python3-vtk9 conflicts with python3-paraview)
  paraview-dev python3-paraview
  # geometry tool
  libcgal-dev
  # tests and post-processing
  libgtest-dev xvfb xauth python3-numpy python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}" >&2
  echo "install-deps: run as root (or with sudo) to install them" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
