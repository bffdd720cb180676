"""Benchmark of railvib_lib.moving and railvib_lib.impact: the moving load, the moving wheel, a wheel flat.

Run:  python benchmarks/bench_moving.py

One function per measurement (more are added to ``main()`` later, e.g. the impact histories):

* a moving-load curve: the deflection under the load at 100 speeds (goal <= 1 s), both methods;
* the moving receptance at 200 frequencies, both methods;
* one wheel-flat impact history of 0.2 s (goal <= 2 s), and the peak-force table.
"""

import time

import numpy as np

import railvib_lib as rv
from railvib_lib import impact as im
from railvib_lib import moving as mv


def _timed(fn, repeat=3):
    best, out = np.inf, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def bench_moving_load_curve(speeds=100):
    """Deflection under a moving constant load at ``speeds`` speeds, 0-300 m/s, per track and
    method."""
    v = np.linspace(0.0, 300.0, speeds)
    for track in (rv.paper_track("booted_sleeper", "rail_pad"), rv.paper_track("floating_slab",
                                                                               "super_elastic")):
        t_res, a = _timed(lambda: mv.dynamic_amplification(track, v, method="residues"))
        t_fft, b = _timed(lambda: mv.dynamic_amplification(track, v, method="fft"), repeat=1)
        print(f"moving-load curve, {speeds} speeds, {track.name}: residues {t_res:.4f} s, fft "
              f"{t_fft:.2f} s "
              f"(goal <= 1 s; methods differ by {np.max(np.abs(a - b)):.1e})")


def bench_moving_receptance(frequencies=200):
    """The moving wheel's receptance at ``frequencies`` frequencies, 1-400 Hz, 160 km/h."""
    f = np.linspace(1.0, 400.0, frequencies)
    track = rv.paper_track("booted_sleeper", "super_elastic")
    t_res, a = _timed(lambda: mv.moving_contact_receptance(track, f, 160 / 3.6, method="residues"))
    t_fft, b = _timed(lambda: mv.moving_contact_receptance(track, f, 160 / 3.6, method="fft"),
                      repeat=1)
    print(f"moving receptance, {frequencies} frequencies, {track.name}: residues {t_res:.4f} s, "
          f"fft {t_fft:.2f} s (differ by {np.max(np.abs(a - b) / np.abs(a)):.1e} relative)")


def bench_impact(repeats: int = 3) -> dict:
    """Time impact_force (1 mm x 50 mm flat, 80 km/h, booted sleeper, rail pad, 0.2 s).

    Then print the peak-force table (four tracks, 40, 80, 120 km/h).
    """
    track = rv.paper_track("booted_sleeper", "rail_pad")
    im.impact_force(track, rv.PAPER_WHEEL, 80 / 3.6, 1e-3, 0.05, 0.2)  # warm-up (imports, caches)
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        hist = im.impact_force(track, rv.PAPER_WHEEL, 80 / 3.6, 1e-3, 0.05, 0.2)
        times.append(time.perf_counter() - t0)
    best = min(times)
    print(f"impact_force, 0.2 s at dt = {hist.dt * 1e6:.1f} us ({hist.t.size} steps): best of "
          f"{repeats} "
          f"{best:.3f} s (goal <= 2 s)")
    speeds = np.array([40.0, 80.0, 120.0])
    print("peak contact force / peak force into the structure, kN (1 mm x 50 mm flat, P0 = 70 "
          "kN assumed)")
    for support in ("booted_sleeper", "floating_slab"):
        for fastener in ("rail_pad", "super_elastic"):
            track = rv.paper_track(support, fastener)
            p = im.peak_impact_force(track, rv.PAPER_WHEEL, speeds / 3.6, 1e-3, 0.05)
            cells = "  ".join(f"{v:.0f} km/h {a / 1e3:6.1f} / {b / 1e3:5.1f}"
                              for v, a, b in zip(speeds, p["peak_force"], p["peak_bearing_force"]))
            print(f"  {support:15s} {fastener:14s} {cells}")
    return {"impact_history_s": best, "steps": hist.t.size}


def main():
    bench_moving_load_curve()
    bench_moving_receptance()
    bench_impact()


if __name__ == "__main__":
    main()
