#!/usr/bin/env bash
# Installs the Debian packages the project needs (only those missing), then configures a
# Release build in ./build and builds it with both cores. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ make cmake pkg-config libpcl-dev libboost-graph-dev libeigen3-dev libflann-dev
          libnanoflann-dev libqhull-dev
          libgtest-dev xvfb xauth python3
          # Python bindings and the Dask batch runner (/usr/bin/python3, Debian's modules)
          python3-dev pybind11-dev python3-numpy python3-pytest python3-dask python3-distributed
          # the bindings with Open3D geometries (test_bindings.py; trimesh is not in Debian 12)
          python3-open3d)
missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi

build_dir=${BUILD_DIR:-build}
if [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build_dir" -j2
