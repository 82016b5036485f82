#!/usr/bin/env bash
# Runs per second of 'rocketsim-cli run --runs N' on 1 and 2 MPI ranks, and
# the cost of the reduction to rank 0 per run (docs/cluster.md).
#   scripts/bench-mpi.sh [BUILD_DIR] [N]
# BUILD_DIR defaults to build-mpi; N to 400. Needs mpirun (Open MPI).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build-mpi}"
n="${2:-400}"
cli="$build/app/rocketsim-cli"
input="$here/tests/data/crs/SimulationInput.xml"
[ -x "$cli" ] || { echo "bench-mpi: $cli not built" >&2; exit 2; }
command -v mpirun >/dev/null || { echo "bench-mpi: mpirun not installed" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mpi=(mpirun --oversubscribe --mca btl self,vader)
[ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)

field() { # field KEY FILE: a number from the summary JSON
  sed -n "s/^  \"$1\": \([-0-9.e+]*\).*/\1/p" "$2" | head -1
}
now() { date +%s.%N; }

run_case() { # run_case LABEL RANKS THREADS EXTRA...
  local label="$1" ranks="$2" threads="$3"; shift 3
  local t0 t1 out="$work/$label"
  t0=$(now)
  if [ "$ranks" = 0 ]; then
    "$cli" run "$input" --runs "$n" --seed 7 --threads "$threads" --summary "$out.json" --quiet "$@" 2>"$out.err"
  else
    ROCKETSIM_MPI_TIMING=1 "${mpi[@]}" -np "$ranks" "$cli" run "$input" --runs "$n" --seed 7 \
      --threads "$threads" --summary "$out.json" --quiet "$@" 2>"$out.err"
  fi
  t1=$(now)
  local wall
  wall=$(echo "$t1 - $t0" | bc -l)
  printf '%-34s wall %7.2f s  %8.1f runs/s (process start included)  engine %s runs/s\n' \
    "$label" "$wall" "$(echo "$n / $wall" | bc -l)" "$(field runs_per_s "$out.json")"
  grep -h "MPI reduction" "$out.err" | sed 's/^rocketsim-cli run: /    /' || true
}

echo "rocketsim-cli ensembles, N = $n runs of $(basename "$input"), $(nproc) cores"
run_case "plain, 1 thread" 0 1
run_case "mpirun -np 1, 1 thread" 1 1
run_case "mpirun -np 2, 1 thread per rank" 2 1
run_case "plain, 2 threads" 0 2
run_case "plain, 1 thread, --csv" 0 1 --csv "$work/p.csv"
run_case "mpirun -np 2, 1 thread, --csv" 2 1 --csv "$work/m.csv"
cmp -s "$work/p.csv" "$work/m.csv" && echo "CSV of 2 ranks == CSV of the plain run" || echo "CSV DIFFERS"
echo "CSV size: $(stat -c %s "$work/p.csv") bytes, $(($(wc -l <"$work/p.csv") - 1)) rows"
