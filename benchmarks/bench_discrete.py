"""Benchmark of the discrete-sleeper model: 241 sleepers x 1,500 frequencies.

Run:  python benchmarks/bench_discrete.py [--sleepers 241] [--frequencies 1500]
"""

import argparse
import time
from dataclasses import replace

import numpy as np

import railvib_lib as rv


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sleepers", type=int, default=241)
    ap.add_argument("--frequencies", type=int, default=1500)
    args = ap.parse_args()
    rail = replace(rv.CHN60, loss_factor=0.02)
    L = 0.6
    track = rv.DiscreteTrack(rail, rv.Layer(100e6 * L, 0.25), 300 * L, rv.Layer(25e6 * L, 0.25), L, args.sleepers)
    f = np.geomspace(10.0, 3000.0, args.frequencies)
    for beam in ("euler", "timoshenko"):
        t0 = time.perf_counter()
        alpha = rv.discrete_rail_receptance(track, f, beam=beam)
        dt = time.perf_counter() - t0
        assert np.all(np.isfinite(alpha))
        print(f"{beam:10s}: {args.sleepers} sleepers x {args.frequencies} frequencies in {dt:.2f} s "
              f"({args.frequencies / dt:.0f} frequencies/s)")


if __name__ == "__main__":
    main()
