#!/usr/bin/env python3
"""The scaling model of docs/ARCHITECTURE.md (issue 21): predicted parallel efficiency of a
3D run decomposed into cubic boxes, one rank a core, from the measured cost of a particle-step
and a stated network.

Per step and rank: compute c * N_r; per halo exchange (two a PEC step: before the density
group and before the rates group), one message to each of m neighbouring boxes (latency
alpha each) and the halo's bytes over the link (bandwidth beta), packed and unpacked through
memory (bandwidth mem); and one all-reduce for the time step (log2 P latencies). The halo of a box of n^3 particles is the particles within a reach of
k spacings of it: the Steiner volume 6 n^2 k + 3 pi n k^2 + 4/3 pi k^3 (the box grown by a
ball, as `Decomposition::halos` takes it).

Usage: python3 scripts/mpi_scaling_model.py [--ns-per-particle-step 4400] [--latency-us 2]
       [--bandwidth-gbs 10] [--bytes 88] [--reach 3.2] [--neighbours 26]
"""
import argparse
import math

parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("--ns-per-particle-step", type=float, default=4400.0,
                    help="one core's cost of a particle-step (tgv3d, EDAC, 32^3 on one thread: 4.4 us)")
parser.add_argument("--latency-us", type=float, default=2.0, help="per message (InfiniBand: 1-2; Ethernet: 20-50)")
parser.add_argument("--bandwidth-gbs", type=float, default=10.0, help="per rank's link, GB/s (InfiniBand HDR: 10-25)")
parser.add_argument("--memory-gbs", type=float, default=5.0, help="one core's copy bandwidth for packing, GB/s")
parser.add_argument("--bytes", type=float, default=96.0,
                    help="per halo particle and step (EDAC 3D: x, p before density; V, rho, v, vhat before rates: 12 doubles)")
parser.add_argument("--reach", type=float, default=3.2, help="support plus skin in particle spacings (quintic, h = dx: 3 + 0.2)")
parser.add_argument("--neighbours", type=int, default=26, help="boxes a box exchanges with")
parser.add_argument("--exchanges", type=int, default=2, help="halo exchanges per step")
args = parser.parse_args()

totals = [1e6, 1e7, 1e8, 1e9]
ranks = [8, 64, 256, 1024]
print(f"| particles | {' | '.join(f'{p} ranks' for p in ranks)} |")
print(f"|---|{'---|' * len(ranks)}")
for total in totals:
    cells = []
    for p in ranks:
        owned = total / p
        n, k = owned ** (1 / 3), args.reach
        halo = 6 * n * n * k + 3 * math.pi * n * k * k + 4 / 3 * math.pi * k ** 3
        compute = args.ns_per_particle_step * 1e-9 * owned
        volume = halo * args.bytes / args.exchanges
        exchange = args.neighbours * args.latency_us * 1e-6 + volume / (args.bandwidth_gbs * 1e9) \
            + 2 * volume / (args.memory_gbs * 1e9)
        communication = args.exchanges * exchange + math.ceil(math.log2(p)) * args.latency_us * 1e-6
        cells.append(f"{compute / (compute + communication):.3f} ({halo / owned:.2f})")
    print(f"| {total:.0e} | {' | '.join(cells)} |")
