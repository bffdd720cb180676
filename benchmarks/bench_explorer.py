"""Benchmark of the pad-stiffness explorer in the kernel: its start and one slider change.

1. ``Explorer()`` in a fresh Python after ``import railvib_lib`` (a subprocess each time), with an
   empty cache folder (the first explorer on a machine: matplotlib draws the static layer) and
   then with that folder filled (every later one). Goal: <= 1 s with the cache.
2. One pad-slider change, 60 values between 10 and 300 MN/m^2: the model, the peaks, the rail
   noise and the message to the browser (the widget's state is set; no front end is connected,
   so nothing is sent). Its median and 90th percentile, and the bytes of the curves' buffer.

What the lecturer waits for, key press to changed pixels, is measured in the browser by
``benchmarks/bench_browser.py``.

Run:  python benchmarks/bench_explorer.py [--changes 60] [--starts 3]
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

START = ("import time, railvib_lib; t = time.perf_counter(); "
         "from railvib_lib.explorer import Explorer; Explorer(); "
         "print(time.perf_counter() - t)")


def start_times(cache: str, n: int) -> list:
    env = dict(os.environ, RAILVIB_CACHE_DIR=cache)
    return [float(subprocess.run([sys.executable, "-c", START], env=env, capture_output=True,
                                 text=True, check=True).stdout.split()[-1]) for _ in range(n)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--changes", type=int, default=60)
    ap.add_argument("--starts", type=int, default=3)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as cache:
        cold = start_times(cache, 1)[0]
        warm = start_times(cache, args.starts)
    print(f"Explorer() in a fresh Python: {cold:.2f} s with an empty cache (draws the layer), "
          f"{np.median(warm):.2f} s with it (median of {args.starts}; goal <= 1 s)")

    from railvib_lib.explorer import Explorer

    explorer = Explorer()
    times = []
    for v in np.geomspace(10, 300, args.changes):
        t0 = time.perf_counter()
        explorer.controls["pad_stiffness"].value = float(v)
        times.append(time.perf_counter() - t0)
    t = np.array(times) * 1e3
    print(f"{len(explorer.f)} frequencies, {args.changes} pad-slider changes: median {np.median(t):.1f} ms, "
          f"90th percentile {np.percentile(t, 90):.1f} ms (model, peaks, rail noise, widget state)")
    print(f"the curves' buffer: {len(explorer.view.ydata):,} bytes a change")


if __name__ == "__main__":
    main()
