#!/usr/bin/env bash
# Speed against PySPH on the 2D Taylor-Green vortex, EDAC, one right after the other on this
# machine: the same scheme (PySPH's EDAC in its transport-velocity form), kernel (quintic,
# h = dx), c0 = 10, PEC integrator and fixed step, the same number of steps.
#
# Usage: bash scripts/compare_pysph.sh [NX] [TF]     (default 100 0.5: 2200 steps)
# The first run installs PySPH 1.0b2 (about 4 minutes; see ../shared/peers/README.md).
set -euo pipefail
NX=${1:-100}; TF=${2:-0.5}
here=$(cd "$(dirname "$0")/.." && pwd)
peer="$here/../shared/peers/pysph_tgv.sh"
[ -f "$peer" ] || { echo "compare_pysph: $peer not found (the shared/ folder beside the repository)" >&2; exit 1; }
cargo build --release --quiet --manifest-path "$here/Cargo.toml"
sph="$here/target/release/sph"
printf '%-8s %-14s %-14s %s\n' threads "PySPH ms/step" "sph ms/step" "speed-up"
for threads in 2 1; do
  pysph=$(bash "$peer" edac "$NX" "$TF" "$threads" | sed -n 's/.*ms\/step=\([0-9.]*\).*/\1/p')
  ours=$("$sph" run tgv2d --scheme edac --nx "$NX" --re 100 --tf "$TF" --outputs 10 --threads "$threads" 2>/dev/null \
    | sed -n 's/.*"ms_per_step": \([0-9.]*\).*/\1/p')
  ratio=$(python3 -c "print(f'{$pysph / $ours:.2f}x')")
  printf '%-8s %-14s %-14s %s\n' "$threads" "$pysph" "$ours" "$ratio"
done
