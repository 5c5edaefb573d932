#!/usr/bin/env bash
# Issue 21's runs under mpirun (`make test-mpi`): tgv2d and tgv3d on 2 and 3
# processes of one thread against one process, every diagnostics row and result within
# round-off; a run on 2 processes twice, identical; and a restart on 3 processes of a run on 2.
# Skipped, with a message, where Open MPI is not installed (`make setup-mpi` installs it).
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v mpirun >/dev/null; then
  echo "mpi-check: skipped: no mpirun here (make setup-mpi installs Open MPI)"
  exit 0
fi
profile=${PROFILE:-release}
cargo build --profile "$profile" --features mpi --bin sph
bin="target/$profile/sph"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# Round-off: sums over neighbours run in another order on each rank.
bound=1e-9
run() {
  local ranks=$1 dir=$2
  shift 2
  if [ "$ranks" = 1 ]; then
    "$bin" run "$@" --threads 1 --out "$dir" >/dev/null
  else
    mpirun -n "$ranks" --allow-run-as-root --oversubscribe --bind-to none "$bin" run "$@" --threads 1 --out "$dir" >/dev/null
  fi
}
for case in "tgv2d --nx 24 --tf 0.1 --outputs 2" "tgv3d --nx 10 --tf 0.1 --outputs 2"; do
  name=${case%% *}
  echo "mpi-check: $case"
  # shellcheck disable=SC2086
  run 1 "$out/$name-1" $case
  for ranks in 2 3; do
    # shellcheck disable=SC2086
    run "$ranks" "$out/$name-$ranks" $case
    python3 scripts/compare_runs.py "$out/$name-1" "$out/$name-$ranks" "$bound"
  done
done
# The same count twice: the same bits.
run 2 "$out/again" tgv2d --nx 24 --tf 0.1 --outputs 2
cmp "$out/tgv2d-2/diagnostics.csv" "$out/again/diagnostics.csv"
echo "mpi-check: two runs on 2 processes: identical diagnostics"
# A run on 2 processes restarted on 3 from its middle snapshot.
middle=$(ls "$out"/tgv2d-2/tgv2d_*.hdf5 | sort -t_ -k2 -n | sed -n 2p)
mkdir -p "$out/restart"
run 3 "$out/restart" tgv2d --tf 0.1 --outputs 2 --restart "$middle"
python3 scripts/compare_runs.py "$out/tgv2d-2" "$out/restart" "$bound"
echo "mpi-check: passed"
