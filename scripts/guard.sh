#!/usr/bin/env bash
# The output guard (issue 12, item 9): SHA-256 of what `sdmesh mesh` writes (OBJ and
# MSH) for every generator model and every test input under tests/data that meshes,
# at --threads 1 and --threads 2. A restructuring must leave every line unchanged.
#
#   scripts/guard.sh [-o FILE] [--compare FILE] [BUILD_DIR]
#
# BUILD_DIR (default build) holds bin/sdmesh. Writes one line per (input, threads,
# format), `sha256  name  threads  ext`, sorted, to stdout or to FILE (-o). Exits 1
# when the 1-thread and 2-thread hashes of an input differ, or (--compare FILE)
# when the lines differ from FILE's (the difference is printed on stderr); 2 for
# bad usage or a missing binary. Inputs that fail to mesh are listed on stderr
# and left out (tests/data/bad is not read). About 15 s on 2 cores.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="build"
out_file=""
compare=""
while (($# > 0)); do
  case "$1" in
    -o) out_file="${2:?-o needs a file}"; shift 2 ;;
    --compare) compare="${2:?--compare needs a file}"; shift 2 ;;
    -h | --help) sed -n '2,13p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "guard: unknown option '$1'" >&2; exit 2 ;;
    *) build="$1"; shift ;;
  esac
done
[[ "$build" = /* ]] || build="$PWD/$build"
sdmesh="$build/bin/sdmesh"
[[ -x "$sdmesh" ]] || { echo "guard: no executable $sdmesh (build first)" >&2; exit 2; }
[[ -z "$compare" || -r "$compare" ]] || { echo "guard: cannot read '$compare'" >&2; exit 2; }

work="$(mktemp -d "${TMPDIR:-/tmp}/sdmesh-guard.XXXXXX")"
trap 'rm -rf "$work"' EXIT

# Generator models, named gen/KIND-SIZE, at modest sizes (the paper's for the surfaces).
inputs=()   # "name|path"
generate() {  # name, then the arguments of `sdmesh generate`
  local name="$1"; shift
  local path="$work/${name//\//_}.mpc"
  "$sdmesh" generate "$@" -o "$path" >/dev/null
  inputs+=("$name|$path")
}
generate gen/plane-holes-0.02 plane-holes --rho 0.02 --seed 1
generate gen/plane-holes-0.05-seed7 plane-holes --rho 0.05 --seed 7
generate gen/plane-holes-0.005 plane-holes --rho 0.005 --seed 1
generate gen/square-lattice-60 square-lattice --n 60 --h 1
generate gen/hex-lattice-30 hex-lattice --n 30 --h 0.5
generate gen/torus-0.35 torus --rho 0.35
generate gen/torus-0.1 torus --rho 0.1
generate gen/torus-0.05 torus --rho 0.05
generate gen/cylinder-sphere-0.09 cylinder-sphere --rho 0.09
generate gen/cylinder-cuboid-0.15 cylinder-cuboid --rho 0.15
generate gen/cylinder-cuboid-0.07 cylinder-cuboid --rho 0.07
generate gen/sphere-cap-10279 sphere-cap --triangles 10279
generate gen/sphere-cap-0.05 sphere-cap --rho 0.05

# Test inputs (tests/data/bad holds only inputs that must fail).
while IFS= read -r -d '' f; do
  inputs+=("${f#"$repo/tests/data/"}|$f")
done < <(find "$repo/tests/data" -path "$repo/tests/data/bad" -prune -o \
              -type f \( -name '*.mpc' -o -name '*.poly' -o -name '*.msh' \) -print0 | sort -z)

lines="$work/lines.txt"
: >"$lines"
status=0
for entry in "${inputs[@]}"; do
  name="${entry%%|*}"
  path="${entry#*|}"
  declare -A hash=()
  failed=""
  for threads in 1 2; do
    for ext in obj msh; do
      mesh="$work/mesh.$ext"
      if ! "$sdmesh" mesh "$path" -o "$mesh" --threads "$threads" >/dev/null 2>"$work/err.txt"; then
        failed="$(head -n 1 "$work/err.txt")"
        break 2
      fi
      hash[$threads.$ext]="$(sha256sum "$mesh" | cut -d' ' -f1)"
      rm -f "$mesh"
    done
  done
  if [[ -n "$failed" ]]; then
    echo "guard: skipped $name (does not mesh: $failed)" >&2
    unset hash
    continue
  fi
  for ext in obj msh; do
    for threads in 1 2; do
      echo "${hash[$threads.$ext]}  $name  $threads  $ext" >>"$lines"
    done
    if [[ "${hash[1.$ext]}" != "${hash[2.$ext]}" ]]; then
      echo "guard: $name: the $ext output differs between 1 and 2 threads" >&2
      status=1
    fi
  done
  unset hash
done

LC_ALL=C sort -k2,2 -k4,4 -k3,3n "$lines" -o "$lines"
if [[ -n "$out_file" ]]; then cp "$lines" "$out_file"; else cat "$lines"; fi

if [[ -n "$compare" ]]; then
  if diff -u "$compare" "$lines" >&2; then
    echo "guard: $(wc -l <"$lines") hashes identical to $compare" >&2
  else
    echo "guard: outputs differ from $compare" >&2
    status=1
  fi
fi
exit "$status"
