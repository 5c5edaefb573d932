#!/bin/bash
# numr AMG-PCG at the 10^5 sizes, with the project's CG as in-process reference, 2 and 1 threads
cd "$(dirname "$0")" && mkdir -p results
for c in 2d:316 3d:46; do for t in 2 1; do
  f=results/numr_${c/:/_}_t$t.txt
  RAYON_NUM_THREADS=$t nice -n 19 /usr/bin/time -v /tmp/amg-target/release/amg-bench $c --solvers jacobi-cg,numr-amg-pcg >/dev/null 2>$f
  grep -E "RESULT|case|Maximum resident|Elapsed" $f
done; done
