#!/usr/bin/env bash
# The distributed benchmark of docs/performance.md: sdmesh-mpi on 1 and 2 ranks (one
# thread each) against the single-node CLI on one thread, on a batch of 16 models
# (sphere caps of 100k to 250k triangles) and on one 64-patch model of 10^6 points
# (bench/patch_grid.py 8 1e6); every output compared byte for byte with the
# single-node one. Usage: bench/mpi_scaling.sh [WORKDIR] (default /tmp/sdmesh-mpi-bench).
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$repo/build/bin"
work="${1:-/tmp/sdmesh-mpi-bench}"
mkdir -p "$work"
cd "$work"
export OMPI_MCA_rmaps_base_oversubscribe=1
mpi=(mpirun --allow-run-as-root --oversubscribe --bind-to none --mca btl self,vader)

# Wall seconds of a command, its output sent to FILE.log.
timed() {
  local log="$1"
  shift
  local start end
  start=$(date +%s.%N)
  "$@" >"$log.log" 2>&1 || true
  end=$(date +%s.%N)
  echo "$end - $start" | bc
}

: >list.txt
for k in $(seq 0 15); do
  [[ -f cap$k.mpc ]] || "$bin/sdmesh" generate sphere-cap --triangles $((100000 + 10000 * k)) -o cap$k.mpc >/dev/null
  echo "cap$k.mpc" >>list.txt
done
[[ -f grid64.mpc ]] || python3 "$repo/bench/patch_grid.py" 8 1e6 grid64.mpc

rm -rf b1 r1 r2 && mkdir -p b1 r1 r2
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "batch of 16 (single node, 1 thread): $(timed batch1 "$bin/sdmesh" batch list.txt -o b1 --threads 1) s"
echo "batch of 16 (1 rank, 1 thread):      $(timed batchr1 "${mpi[@]}" -np 1 "$bin/sdmesh-mpi" batch list.txt -o r1 --threads-per-rank 1) s"
echo "batch of 16 (2 ranks, 1 thread each): $(timed batchr2 "${mpi[@]}" -np 2 "$bin/sdmesh-mpi" batch list.txt -o r2 --threads-per-rank 1) s"
for d in r1 r2; do diff -r b1 "$d" >/dev/null && echo "  $d: identical to the single-node batch" || echo "  $d: DIFFERS"; done

echo "64 patches, 10^6 points (single node, 1 thread): $(timed mesh1 "$bin/sdmesh" mesh grid64.mpc -o grid64-1.obj --threads 1) s"
grep -o 'read .*)' mesh1.log | sed 's/^/  /'
for k in 1 2; do
  echo "64 patches, 10^6 points ($k rank(s), 1 thread each): $(timed meshr$k "${mpi[@]}" -np $k "$bin/sdmesh-mpi" mesh grid64.mpc -o grid64-r$k.obj --threads-per-rank 1) s"
  grep -o 'read .*)' meshr$k.log | sed 's/^/  /'
  cmp -s grid64-1.obj grid64-r$k.obj && echo "  identical to sdmesh mesh" || echo "  DIFFERS from sdmesh mesh"
done
