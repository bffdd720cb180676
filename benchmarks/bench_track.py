"""Benchmark of the continuous track model.

Times, on the paper's booted-sleeper track with the rail pad:

* ``rail_receptance`` and ``force_transmissibility`` on 10^6 frequencies;
* a bare, straight-line numpy evaluation of the same closed forms (no input
  checks, no branch guards): the floor the library should stay within 3x of;
* a paper-literal implementation, one frequency at a time: ``numpy.roots`` of
  Eq. (8), pick the two roots with negative real part, C1 and C2 from Eq. (10),
  and ``scipy.integrate.quad`` of k_b X_s(z) for Eq. (12), on fewer points.

Run:  python benchmarks/bench_track.py [--points 1000000] [--literal-points 200]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from scipy import integrate

import railvib_lib as rv


def best_time(fn, repeat=5):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def bare_closed_form(f, kp0, kb0, eta, rho_l, m_r, ei):
    """Straight-line numpy: Eqs. (4), (8), (10) at z = 0 and the closed-form Eq. (12)."""
    w2 = (2 * np.pi * f) ** 2
    kp = kp0 * (1 + 1j * eta)
    kb = kb0 * (1 + 1j * eta)
    d = kp + kb - rho_l * w2
    kf = kp * (kb - rho_l * w2) / d
    s = np.sqrt(np.sqrt((m_r * w2 - kf) / ei))
    k1, k2 = -s, -1j * s
    x0 = -1 / (2 * ei * k1 * (k2**2 - k1**2)) - 1 / (2 * ei * k2 * (k1**2 - k2**2))
    tf = np.abs(kp * kb / (kp * (kb - rho_l * w2) - m_r * w2 * d))
    return x0, tf


def paper_literal(f, track):
    """One frequency at a time, as the paper describes it."""
    ei, m_r = track.rail.bending_stiffness, track.rail.mass_per_length
    x0 = np.empty(len(f), complex)
    tf = np.empty(len(f))
    for i, fi in enumerate(f):
        w2 = (2 * np.pi * fi) ** 2
        kp = track.pad.stiffness * (1 + 1j * track.pad.loss_factor)
        kb = track.bearing.stiffness * (1 + 1j * track.bearing.loss_factor)
        kf = kp * (kb - track.mass * w2) / (kp + kb - track.mass * w2)
        roots = np.roots([ei, 0, 0, 0, kf - m_r * w2])  # Eq. (8)
        k1, k2 = roots[np.argsort(roots.real)[:2]]  # the two with negative real part
        c1 = -1 / (2 * ei * k1 * (k2**2 - k1**2))
        c2 = -1 / (2 * ei * k2 * (k1**2 - k2**2))
        x0[i] = c1 + c2
        ratio = kb * kp / (kp + kb - track.mass * w2)
        zmax = 50 / min(-k1.real, -k2.real)

        def xs(z, part):
            return part(ratio * (c1 * np.exp(k1 * z) + c2 * np.exp(k2 * z)))

        re = integrate.quad(xs, 0, zmax, args=(np.real,), limit=400)[0]
        im = integrate.quad(xs, 0, zmax, args=(np.imag,), limit=400)[0]
        tf[i] = abs(2 * (re + 1j * im))
    return x0, tf


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--points", type=int, default=1_000_000)
    ap.add_argument("--literal-points", type=int, default=200)
    args = ap.parse_args()

    track = rv.paper_track("booted_sleeper", "rail_pad")
    f = np.linspace(0.0, 5000.0, args.points)
    consts = (track.pad.stiffness, track.bearing.stiffness, 0.25, track.mass, track.rail.mass_per_length,
              track.rail.bending_stiffness)

    t_rec, x_lib = best_time(lambda: rv.rail_receptance(track, f))
    t_tf, tf_lib = best_time(lambda: rv.force_transmissibility(track, f))
    t_bare, (x_bare, tf_bare) = best_time(lambda: bare_closed_form(f, *consts))
    t_lib = t_rec + t_tf
    f_lit = np.linspace(0.0, 600.0, args.literal_points)  # the paper's range; quad struggles above
    t_lit, (x_lit, tf_lit) = best_time(lambda: paper_literal(f_lit, track), repeat=1)

    # the three routes must agree before their speeds mean anything
    assert np.allclose(x_lib, x_bare, rtol=1e-12) and np.allclose(tf_lib, tf_bare, rtol=1e-12)
    assert np.allclose(rv.rail_receptance(track, f_lit), x_lit, rtol=1e-8)
    assert np.allclose(rv.force_transmissibility(track, f_lit), tf_lit, rtol=1e-5)

    n = args.points
    print(f"frequencies: {n:,} (library and bare), {args.literal_points} (paper-literal)")
    print(f"rail_receptance          {t_rec * 1e3:9.1f} ms   {n / t_rec:14,.0f} points/s")
    print(f"force_transmissibility   {t_tf * 1e3:9.1f} ms   {n / t_tf:14,.0f} points/s")
    print(f"library, both            {t_lib * 1e3:9.1f} ms   {n / t_lib:14,.0f} points/s")
    print(f"bare numpy, both         {t_bare * 1e3:9.1f} ms   {n / t_bare:14,.0f} points/s")
    print(f"paper-literal, both      {t_lit * 1e3:9.1f} ms   {args.literal_points / t_lit:14,.0f} points/s")
    print(f"library / bare time ratio:        {t_lib / t_bare:8.2f}  (target <= 3)")
    print(f"paper-literal / library per point: {(t_lit / args.literal_points) / (t_lib / n):8.0f}x slower")


if __name__ == "__main__":
    main()
