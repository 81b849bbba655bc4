#!/usr/bin/env bash
# Installs the Debian 12 packages sdmesh needs (only those missing), then configures
# and builds a Release build in <repo>/build. Works from any current folder.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# Build: the compiler, CMake and the six libraries; the CLI alone also needs CLI11
# (arguments, subcommands, help) and nlohmann-json (its --report files), both
# header-only; sdmesh-mpi (distributed/) needs Open MPI. Tests: gmsh and python3-meshio (written files must open in both),
# python3-gmsh and tetgen (Gmsh's 3D mesher and TetGen fill our closed outputs),
# clang (libFuzzer targets). Bench: libcgal-dev with libgmp-dev and libmpfr-dev
# (optional peers, bench/ only). The Python package (python/): pybind11 and numpy to
# build it, pytest (and python3-meshio) to test it, all for Debian's python3.
packages=(build-essential cmake libtbb-dev libeigen3-dev libnanoflann-dev libopenmesh-dev catch2 libbenchmark-dev
          libcli11-dev nlohmann-json3-dev openmpi-bin libopenmpi-dev
          pybind11-dev python3-dev python3-numpy python3-pytest
          gmsh python3-meshio python3-gmsh tetgen clang libcgal-dev libgmp-dev libmpfr-dev)

missing=()
for p in "${packages[@]}"; do
  status="$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)"
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]} > 0)); then
  echo "setup: installing ${missing[*]}"
  if [[ "$(id -u)" -eq 0 ]]; then
    as_root=()
  elif command -v sudo >/dev/null 2>&1; then
    as_root=(sudo)
  else
    echo "setup: missing packages (${missing[*]}) and neither root nor sudo; install them and rerun" >&2
    exit 1
  fi
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
fi

cmake -S "$repo" -B "$repo/build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$repo/build" -j"$(nproc)"
