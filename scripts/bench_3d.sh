#!/usr/bin/env bash
# Speed in 3D against 2D: the same scheme (EDAC), kernel (quintic, h = Δx), integrator and
# number of particles, one run right after the other on this machine. Prints the ns per
# particle-step of each part of a step and of the whole, the 3D/2D ratio, and that ratio per
# neighbour pair (the pairs within the kernel's support, 3h: π·3² ≈ 28.3 per particle in 2D,
# 4/3·π·3³ ≈ 113.1 in 3D; the lists, with the skin, hold (1.2)^D as many).
#
# Usage: bash scripts/bench_3d.sh [NX3] [STEPS]     (default 32 30: 32³ against 181²)
# Options for both runs in SPH_FLAGS (SPH_FLAGS=--scalar: every pair loop one neighbour at a time).
set -euo pipefail
NX3=${1:-32}; STEPS=${2:-30}
here=$(cd "$(dirname "$0")/.." && pwd)
cargo build --release --quiet --manifest-path "$here/Cargo.toml"
sph="$here/target/release/sph"
NX2=$(python3 -c "print(round($NX3 ** 1.5))")
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
for threads in 1 2; do
  "$sph" run tgv2d --nx "$NX2" --max-steps "$STEPS" --outputs 1 --threads "$threads" --quiet ${SPH_FLAGS:-} > "$out/2d-$threads.json"
  "$sph" run tgv3d --nx "$NX3" --max-steps "$STEPS" --outputs 1 --rows-per-output 1 --threads "$threads" --quiet \
    ${SPH_FLAGS:-} > "$out/3d-$threads.json"
done
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
pairs = {2: 28.274, 3: 113.097}
print(f"{'threads':<8}{'part':<18}{'2D ns/particle-step':>21}{'3D ns/particle-step':>21}{'3D/2D':>8}{'per pair':>10}")
for threads in (1, 2):
    runs = {d: json.load(open(f"{out}/{d}d-{threads}.json")) for d in (2, 3)}
    def ns(run, part=None):
        seconds = run["wall_seconds"] if part is None else next(p["seconds"] for p in run["seconds_by_part"] if p["part"] == part)
        return seconds * 1e9 / (run["particles"] * run["steps"])
    for part in ["neighbour search", "density", "rates", None]:
        a, b = ns(runs[2], part), ns(runs[3], part)
        ratio = b / a
        print(f"{threads:<8}{part or 'whole step':<18}{a:>21.1f}{b:>21.1f}{ratio:>8.2f}{ratio * pairs[2] / pairs[3]:>10.2f}")
    print(f"{threads:<8}{'ms per step':<18}{runs[2]['ms_per_step']:>21.1f}{runs[3]['ms_per_step']:>21.1f}"
          f"   ({runs[2]['particles']} and {runs[3]['particles']} particles)")
PY
