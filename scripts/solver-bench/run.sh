#!/bin/bash
# Re-run: bash scripts/solver-bench/run.sh [CASES...]   (results in scripts/solver-bench/results/, not committed)
# Builds (nice, release, CARGO_TARGET_DIR=/tmp/amg-target) then runs every case with 2 and 1 rayon threads.
set -u
export CARGO_TARGET_DIR=/tmp/amg-target
cd "$(dirname "$0")" && mkdir -p results && nice -n 19 cargo build --release -q || exit 1
SOLVERS=${SOLVERS:-jacobi-cg,nsl-amg-pcg,del-ls-ilu0-pcg}
CASES=${*:-2d:100 2d:316 3d:32 3d:46}
for c in $CASES; do
  for t in 2 1; do
    f=results/${c/:/_}_t$t.txt
    RAYON_NUM_THREADS=$t nice -n 19 /usr/bin/time -v $CARGO_TARGET_DIR/release/amg-bench $c --solvers $SOLVERS ${REPS:+--reps $REPS} >/dev/null 2>$f
    grep -E "RESULT|case|Maximum resident|Elapsed" $f
  done
done
