#!/usr/bin/env bash
# Builds oneTBB with ThreadSanitizer for the `tsan` preset (.ci/run's tsan stage).
#
# Debian's libtbb is not built with -fsanitize=thread, so TSan cannot see how TBB
# hands a task to a worker and reports every parallel_for as a race. This script
# takes the source of the very libtbb12 that scripts/setup.sh installed (Debian's
# source package onetbb, with Debian's patches) from Debian's archive with
# `apt-get source`, and builds only the tbb library with TBB_SANITIZE=thread
# (no tests, no tbbmalloc, no tbbbind) into
#   <repo>/build-tsan-tbb/prefix   (lib/libtbb.so.12, include/, lib/cmake/TBB/)
# which the `tsan` preset finds through TBB_DIR. A prefix built for the same
# source version, compiler and flags is kept: a rerun does nothing.
#
# Needs: libtbb12 installed (scripts/setup.sh), a C++ compiler and CMake. Adds, as
# root or through sudo and only when apt knows no source for onetbb, a deb-src
# entry (/etc/apt/sources.list.d/sdmesh-deb-src.sources, the URIs, suites and
# keyring of debian.sources), and installs dpkg-dev if missing.
# SDMESH_TBB_JOBS (default: nproc) sets the build's parallelism.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
root="$repo/build-tsan-tbb"
prefix="$root/prefix"
stamp="$prefix/sdmesh-tsan-tbb.stamp"
jobs="${SDMESH_TBB_JOBS:-$(nproc)}"

say() { echo "tsan_tbb: $*"; }
die() { echo "tsan_tbb: $*" >&2; exit 1; }

version="$(dpkg-query -W -f='${source:Version}' libtbb12 2>/dev/null || true)"
[[ -n "$version" ]] || die "libtbb12 is not installed (run scripts/setup.sh first)"
upstream="${version%-*}"   # 2021.8.0-2+deb12u1 -> 2021.8.0
upstream="${upstream#*:}"

cxx="${CXX:-c++}"
compiler="$("$cxx" --version | head -n 1)"
flags="-fsanitize=thread -fno-omit-frame-pointer"
options=(-DCMAKE_BUILD_TYPE=RelWithDebInfo
         "-DCMAKE_CXX_FLAGS=-fno-omit-frame-pointer"
         -DTBB_SANITIZE=thread
         -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBB_STRICT=OFF -DTBB4PY_BUILD=OFF
         -DTBBMALLOC_BUILD=OFF -DTBBMALLOC_PROXY_BUILD=OFF
         -DTBB_DISABLE_HWLOC_AUTOMATIC_SEARCH=ON
         -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_INSTALL_LIBDIR=lib)
want="onetbb $version; $compiler; $flags; ${options[*]}"

if [[ -f "$stamp" && "$(cat "$stamp")" == "$want" && -f "$prefix/lib/libtbb.so.12" \
      && -f "$prefix/lib/cmake/TBB/TBBConfig.cmake" ]]; then
  say "kept $prefix (onetbb $version, TBB_SANITIZE=thread)"
  exit 0
fi

if [[ "$(id -u)" -eq 0 ]]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  as_root=(sh -c 'echo "tsan_tbb: needs root or sudo to run: $*" >&2; exit 1' --)
fi
apt_get() { "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get "$@"; }

# dpkg-source (dpkg-dev) unpacks the source package; build-essential brings it.
if [[ "$(dpkg-query -W -f='${Status}' dpkg-dev 2>/dev/null || true)" != "install ok installed" ]]; then
  say "installing dpkg-dev"
  apt_get update
  apt_get install -y --no-install-recommends dpkg-dev
fi

has_source() { apt-cache showsrc onetbb 2>/dev/null | grep -qx "Version: $version"; }

if ! has_source; then
  list=/etc/apt/sources.list.d/sdmesh-deb-src.sources
  if [[ ! -f "$list" ]]; then
    if [[ -f /etc/apt/sources.list.d/debian.sources ]]; then
      # The same stanzas with Types: deb-src (deb822).
      entry="$(sed -E 's/^Types:.*/Types: deb-src/' /etc/apt/sources.list.d/debian.sources)"
    elif [[ -f /etc/apt/sources.list ]] && grep -qE '^deb ' /etc/apt/sources.list; then
      entry="$(sed -nE 's/^deb (.*)/deb-src \1/p' /etc/apt/sources.list)"
      list=/etc/apt/sources.list.d/sdmesh-deb-src.list
    else
      die "no Debian archive entry (debian.sources or sources.list) to derive a deb-src entry from"
    fi
    say "adding $list (deb-src)"
    printf '# Added by sdmesh scripts/tsan_tbb.sh: source packages, for oneTBB with TSan.\n%s\n' \
      "$entry" | "${as_root[@]}" tee "$list" >/dev/null
  fi
  apt_get update
  has_source || die "apt knows no source package onetbb $version (apt-cache showsrc onetbb)"
fi

src="$root/src"
rm -rf "$src" "$root/build" "$prefix"
mkdir -p "$src"
say "fetching onetbb $version (apt-get source)"
if ! (cd "$src" && apt-get source "onetbb=$version"); then
  say "apt-get source failed; trying --download-only, then dpkg-source -x"
  rm -rf "${src:?}"/*
  (cd "$src" && apt-get source --download-only "onetbb=$version" &&
    dpkg-source -x ./*.dsc "onetbb-$upstream") ||
    die "could not fetch or unpack onetbb $version"
fi
tree="$src/onetbb-$upstream"
[[ -f "$tree/CMakeLists.txt" ]] || die "no $tree/CMakeLists.txt after unpacking"

say "building libtbb with TBB_SANITIZE=thread (-j$jobs)"
start=$SECONDS
cmake -S "$tree" -B "$root/build" "${options[@]}" >"$root/configure.log" 2>&1 ||
  { cat "$root/configure.log" >&2; die "configure failed"; }
cmake --build "$root/build" -j"$jobs" >"$root/build.log" 2>&1 ||
  { tail -n 50 "$root/build.log" >&2; die "build failed (log: $root/build.log)"; }
cmake --install "$root/build" >"$root/install.log" 2>&1 ||
  { cat "$root/install.log" >&2; die "install failed"; }
[[ -f "$prefix/lib/libtbb.so.12" ]] || die "no $prefix/lib/libtbb.so.12 after install"
[[ "$(nm -D "$prefix/lib/libtbb.so.12" | grep -c ' __tsan_')" -gt 0 ]] || die "$prefix/lib/libtbb.so.12 is not instrumented"
printf '%s\n' "$want" >"$stamp"
rm -rf "$root/build" "$src"
say "built $prefix in $((SECONDS - start)) s"
