#!/usr/bin/python3
# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""The parallel efficiency of sphFoam -parallel on paper, for 1e8 to 1e9
particles on 64 to 4096 cores (doc/parallel.md explains each input).

Per rank of n particles on T cores (hybrid MPI + OpenMP), per step:

  compute   t_c = n tau / (T e_T)            tau: one core's ns per particle-step
  halos     h   = 6 n^(2/3) w + 12 n^(1/3) w^2 + 8 w^3 (3D; 4 n^(1/2) w + 4 w^2 in 2D)
                                             the particles within w spacings of
                                             a cubic (square) subdomain's faces
  CPU       t_h = n s + h c                  s: the per-particle scans (migration,
                                             halo build), c: pack, copy, unpack
                                             of one halo particle per step
  network   t_n = k h B r / beta + m alpha   B bytes per halo record, k records
                                             per step, r ranks per node sharing
                                             the node's bandwidth beta, m
                                             messages of latency alpha
  balance   t_b = i t_c                      i: the largest rank's excess
  E = t_c / (t_c + t_h + t_n + t_b)

usage: tests/benchmark/scalingModel.py [--tau 1800] [--dim 3] [--markdown]
"""
import argparse

ap = argparse.ArgumentParser()
ap.add_argument("--dim", type=int, default=3)
ap.add_argument("--tau", type=float, default=1800.0, help="ns per particle-step on one core (3D: 1800, 2D: 190)")
ap.add_argument("--w", type=float, default=3.1, help="halo width in spacings (measured: 3.1 for h = 1.414 dx)")
ap.add_argument("--bytes", type=float, default=185.0, help="bytes per halo record (measured: 148 in 2D, 185 in 3D)")
ap.add_argument("--records", type=float, default=2.05, help="records per halo particle per step (build, refresh, flags)")
ap.add_argument("--scan", type=float, default=10.0, help="ns per owned particle per step for the scans")
ap.add_argument("--copy", type=float, default=250.0, help="ns per halo particle per step to pack, copy and unpack")
ap.add_argument("--beta", type=float, default=10e9, help="bytes/s per node (100 Gb/s InfiniBand: about 10e9)")
ap.add_argument("--alpha", type=float, default=2e-6, help="s per message")
ap.add_argument("--cores-per-node", type=int, default=64)
ap.add_argument("--threads", type=int, default=8, help="cores per rank")
ap.add_argument("--thread-efficiency", type=float, default=0.9)
ap.add_argument("--imbalance", type=float, default=0.05, help="the largest rank's excess (measured mean: 5 %)")
ap.add_argument("--threaded-halos", action="store_true",
                help="the halo scans and copies on every thread of a rank (they are serial now)")
ap.add_argument("--markdown", action="store_true")
args = ap.parse_args()


def model(N, cores):
    ranks = max(cores//args.threads, 1)
    n = N/ranks
    w = args.w
    if args.dim == 3:
        h = 6*n**(2/3)*w + 12*n**(1/3)*w**2 + 8*w**3
        neighbours = 26
    else:
        h = 4*n**0.5*w + 4*w**2
        neighbours = 8
    if ranks == 1:
        h = 0
    tc = n*args.tau*1e-9/(args.threads*args.thread_efficiency)
    th = (n*args.scan + h*args.copy)*1e-9
    if args.threaded_halos:
        th /= args.threads*args.thread_efficiency
    rpn = max(min(args.cores_per_node//args.threads, ranks), 1)
    tn = args.records*h*args.bytes*rpn/args.beta + (3*neighbours + 12*max(ranks.bit_length(), 1))*args.alpha
    tb = args.imbalance*tc
    E = tc/(tc + th + tn + tb)
    return ranks, n, h/n if n else 0, tc, th, tn, tb, E


rows = []
for N in (1e8, 1e9):
    for cores in (64, 512, 4096):
        rows.append((N, cores) + model(N, cores))
if args.markdown:
    print("| particles | cores | ranks x threads | particles per rank | halo / owned | compute [s/step] |"
          " halo CPU | network | imbalance | efficiency |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for N, cores, ranks, n, hf, tc, th, tn, tb, E in rows:
        print("| %.0e | %d | %d x %d | %.2e | %.1f %% | %.3g | %.3g | %.3g | %.3g | %.0f %% |"
              % (N, cores, ranks, args.threads, n, 100*hf, tc, th, tn, tb, 100*E))
else:
    for r in rows:
        print("N %.0e cores %5d ranks %4d n %.2e halo %.3f tc %.3g th %.3g tn %.3g tb %.3g E %.2f" % r)
