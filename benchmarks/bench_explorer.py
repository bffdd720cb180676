"""Benchmark of the pad-stiffness explorer: one slider change plus ``figure.canvas.draw()``.

Runs under the Agg backend with the default 2,000 frequencies, moves the
``pad_stiffness`` slider through 60 values between 10 and 300 MN/m^2, and
reports the median and the 90th percentile of (change + full draw). The goal is
50 ms or less on a 2-core machine.

Run:  python benchmarks/bench_explorer.py [--changes 60]
"""

import argparse
import time

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402

from railvib_lib.explorer import Explorer  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--changes", type=int, default=60)
    args = ap.parse_args()
    explorer = Explorer()
    explorer.figure.canvas.draw()  # first draw renders the static layer into its cache
    values = np.geomspace(10, 300, args.changes)
    times, model = [], []
    for v in values:
        t0 = time.perf_counter()
        explorer.controls["pad_stiffness"].value = float(v)
        t1 = time.perf_counter()
        explorer.figure.canvas.draw()
        t2 = time.perf_counter()
        times.append(t2 - t0)
        model.append(t1 - t0)
    t = np.array(times) * 1e3
    print(f"{len(explorer.f)} frequencies, {args.changes} slider changes (Agg)")
    print(f"change + draw: median {np.median(t):.1f} ms, 90th percentile {np.percentile(t, 90):.1f} ms (goal <= 50 ms)")
    print(f"of which the change (model, set_data, readout): median {np.median(model) * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
