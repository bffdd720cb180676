"""Figures of lecture 03 (force transmissibility, Eqs. 12-13, Figs. 2-3).

Everything is computed from the library's public functions; nothing here holds an exercise's
answer. Frequencies are in Hz, stiffnesses per metre of one rail in N/m^2, masses in kg/m.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from scipy import optimize

from .. import explorer as _explorer
from .. import plotting as _plotting
from .. import track as _track
from ..parameters import FASTENERS, SUPPORTS, Track, paper_track

__all__ = ["area_figure", "band_edges", "fig2_with_crossings", "mode_shapes",
           "mode_shapes_figure", "pad_peak_figure", "single_mass_figure"]


def _subplots(nrows, ncols, width=6.2, height=4.2, **kw):
    import matplotlib.pyplot as plt

    _plotting.apply_style()
    return plt.subplots(nrows, ncols, figsize=(width * ncols, height * nrows),
                        constrained_layout=True, **kw)


def area_figure(track: Track, f=(20.0, 60.0, 150.0), z_max=20.0):
    """Eq. (12) as an area: the bearing force per metre along the track, and its running integral.

    Left: |k_b X_s(z)|/F (1/m) against z for a few frequencies. Right: the running integral
    |2 int_0^Z k_b X_s dz|/F (trapezoidal rule on a 1 cm grid) against Z, with the closed form
    T_F of the library dashed: the area under the left curves converges to Eq. (13).

    Parameters
    ----------
    track : Track
        The track.
    f : sequence of float
        Frequencies, Hz.
    z_max : float
        Length of track shown, m.

    Returns
    -------
    matplotlib.figure.Figure
    """
    f = np.asarray(f, dtype=float)
    z = np.linspace(0.0, z_max, int(round(100 * z_max)) + 1)
    kb = track.bearing.dynamic_stiffness(f)
    density = kb[:, None] * _track.mass_receptance(track, f, z)  # 1/m, per newton of load
    steps = 0.5 * (density[:, 1:] + density[:, :-1]) * np.diff(z)
    running = 2 * np.concatenate([np.zeros((len(f), 1)), np.cumsum(steps, axis=1)], axis=1)
    closed = _track.force_transmissibility(track, f)
    fig, (left, right) = _subplots(1, 2)
    for j, fj in enumerate(f):
        left.plot(z, np.abs(density[j]), color=f"C{j}", label=f"{fj:g} Hz")
        right.plot(z, np.abs(running[j]), color=f"C{j}", label=f"{fj:g} Hz, running integral")
        right.axhline(closed[j], color=f"C{j}", ls="--", lw=1.0)
    left.set_xlabel("distance from the load $z$ (m)")
    left.set_ylabel(r"bearing force per metre $|k_bX_s(z)|/F$ (1/m)")
    left.set_title(f"(a) {track.name}: the integrand of Eq. (12)")
    left.legend(loc="upper right")
    right.plot([], [], color="0.4", ls="--", lw=1.0, label="closed form $T_F$")
    right.set_xlabel("length of track integrated, $-Z$ to $Z$ (m)")
    right.set_ylabel(r"$|2\int_0^Z k_bX_s\,dz|/F$ (–)")
    right.set_title("(b) the area tends to the closed form (dashed)")
    right.legend(loc="upper right")
    for ax in (left, right):
        ax.set_xlim(0, z_max)
        ax.set_ylim(bottom=0)
    return fig


def single_mass_figure(etas=(0.0, 0.1, 0.25, 0.5)):
    """Transmissibility of one mass on a spring k(1 + i eta): |F_ground/F| against f/f_n.

    Every curve crosses one at f/f_n = sqrt(2), whatever the loss factor.

    Parameters
    ----------
    etas : sequence of float
        Loss factors of the spring (-).

    Returns
    -------
    matplotlib.figure.Figure
    """
    r = np.geomspace(0.1, 10.0, 2000)  # f / f_n, an even count: r = 1 is not on it
    fig, ax = _subplots(1, 1, width=7.0)
    for j, eta in enumerate(etas):
        t = np.abs((1 + 1j * eta) / (1 + 1j * eta - r**2))
        ax.plot(r, t, color=f"C{j}", label=rf"$\eta$ = {eta:g}")
    ax.axvline(np.sqrt(2), color="k", ls=":", lw=1.0)
    ax.axhline(1.0, color="0.5", lw=0.8)
    ax.text(np.sqrt(2) * 1.05, 12, r"$f/f_n=\sqrt{2}$", fontsize=9)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(r[0], r[-1])
    ax.set_ylim(1e-2, 30)
    ax.set_xlabel(r"frequency ratio $f/f_n$ (–), $f_n=\sqrt{k_b/\rho_l}/2\pi$")
    ax.set_ylabel(r"$|F_b/F| = |k_b/(k_b-\rho_l\omega^2)|$ (–)")
    ax.set_title(r"one mass $\rho_l$ on a spring $k_b(1+i\eta)$")
    ax.legend(loc="lower left")
    return fig


def fig2_with_crossings(f=_plotting.PAPER_FREQUENCIES):
    """The paper's Fig. 2 (``plotting.fig2``) with sqrt(2) f_n and the actual T_F = 1 crossings.

    In each panel a dotted line marks sqrt(2) f_n (f_n = ``natural_frequency``) and a dot marks,
    on each fastener's T_F curve, the frequency above which T_F < 1. The legend does not print the
    crossings' frequencies (one of them is the answer to an exercise).

    Parameters
    ----------
    f : array_like, optional
        Frequencies, Hz.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = _plotting.fig2(f)
    for ax, support in zip(fig.axes, SUPPORTS):
        fn = _track.natural_frequency(paper_track(support))
        ax.axvline(np.sqrt(2) * fn, color="k", ls=":", lw=1.0)
        ax.text(np.sqrt(2) * fn * 1.05, 5.0, rf"$\sqrt{{2}}f_n$ = {np.sqrt(2) * fn:.1f} Hz",
                fontsize=8)
        for fastener in FASTENERS:
            track = paper_track(support, fastener)
            x = optimize.brentq(lambda x: _track.force_transmissibility(track, x) - 1.0,
                                fn, 2 * fn)
            ax.plot([x], [1.0], "o", color="C3", ms=6, mfc="none" if fastener == "super_elastic"
                    else "C3", label=f"$T_F$ falls below 1, {FASTENERS[fastener]['label']}")
        ax.legend(loc="lower left")
    return fig


def mode_shapes(track: Track):
    """Natural frequencies and mode shapes of the two-mass system behind Eq. (12), undamped.

    The rail's mass m_r on the pad k_p over the mass layer rho_l on the bearing k_b, per metre:
    the eigenvectors of (K - omega^2 M) x = 0 (``scipy.linalg.eigh``), each scaled so that the
    rail's amplitude is 1.

    Parameters
    ----------
    track : Track
        The track (the layers' real stiffnesses are used).

    Returns
    -------
    frequencies : numpy.ndarray
        (lower, upper), Hz; they agree with ``explorer.two_mass_natural_frequencies``.
    shapes : numpy.ndarray
        Shape (2, 2): ``shapes[j] = (X_r, X_s)`` of mode j, with X_r = 1 (downward positive).
    """
    kp, kb = track.pad.stiffness, track.bearing.stiffness
    K = np.array([[kp, -kp], [-kp, kp + kb]])
    M = np.diag([track.rail.mass_per_length, track.mass])
    w2, vectors = scipy.linalg.eigh(K, M)
    frequencies = np.sqrt(w2) / (2 * np.pi)
    if not np.allclose(frequencies, _explorer.two_mass_natural_frequencies(track), rtol=1e-9):
        raise AssertionError("eigh and explorer.two_mass_natural_frequencies disagree")
    return frequencies, (vectors / vectors[0]).T


def mode_shapes_figure(tracks):
    """The two mode shapes of the two-mass system, as arrows for the rail and the mass layer.

    One panel per track; in each, the lower mode (left) and the upper mode (right): an arrow for
    the rail (top) and one for the sleeper or slab (bottom), their lengths and directions the
    eigenvector's (rail scaled to 1, downward), with X_s/X_r written beside them.

    Parameters
    ----------
    tracks : sequence of Track
        The tracks, e.g. the paper's four.

    Returns
    -------
    matplotlib.figure.Figure
    """
    tracks = list(tracks)
    ncols = 2 if len(tracks) > 1 else 1
    nrows = -(-len(tracks) // ncols)
    fig, axes = _subplots(nrows, ncols, width=6.2, height=3.6, squeeze=False)
    levels = {"rail": 1.0, "mass": 0.0}
    for ax, tr in zip(axes.flat, tracks):
        freqs, shapes = mode_shapes(tr)
        for x0, name, fj, (xr, xs) in zip((0.0, 1.0), ("lower", "upper"), freqs, shapes):
            for what, amp, colour in (("rail", xr, "C0"), ("mass", xs, "C2")):
                y = levels[what]
                ax.plot([x0 - 0.3, x0 + 0.3], [y, y], color=colour, lw=4, solid_capstyle="butt")
                scale = 1.0 if abs(amp) > 0.15 else 5.0  # magnify a small motion, and say so
                start = y - 0.03 * np.sign(amp)
                ax.annotate("", xy=(x0, start - 0.55 * scale * amp), xytext=(x0, start),
                            arrowprops=dict(arrowstyle="-|>", color=colour, lw=2.2,
                                            alpha=1.0 if scale == 1 else 0.55))
                if scale != 1:
                    ax.text(x0 - 0.05, y + 0.12 * np.sign(-amp), "×5", ha="right",
                            color=colour, fontsize=9)
            ax.text(x0 + 0.08, 0.5, f"$X_s/X_r$ = {xs:+.2f}", fontsize=9)
            ax.text(x0, 1.62, f"{name} mode, {fj:.1f} Hz", ha="center", fontsize=10)
        ax.text(-0.48, 1.0, "rail $m_r$", color="C0", ha="right", va="center", fontsize=9)
        ax.text(-0.48, 0.0, "sleeper/slab $\\rho_l$", color="C2", ha="right", va="center",
                fontsize=9)
        ax.set_title(tr.name)
        ax.set_xlim(-1.05, 1.55)
        ax.set_ylim(-0.7, 1.8)
        ax.set_xticks([])
        ax.set_yticks([])
        ax.grid(False)
        for side in ("left", "bottom"):
            ax.spines[side].set_visible(False)
    for ax in list(axes.flat)[len(tracks):]:
        ax.set_visible(False)
    fig.suptitle("modes of $(K-\\omega^2M)x=0$: arrows downward = positive displacement "
                 "(rail scaled to 1)", fontsize=10)
    return fig


def pad_peak_figure(pads=np.geomspace(10e6, 400e6, 25), f=np.arange(5.0, 600.0, 0.1)):
    """The pad-force peak against the pad stiffness, and three estimates of it.

    For each support: the damped peak of |F_pad|/F (``pad_force_transmissibility``, dots), the
    upper two-mass frequency (``explorer.two_mass_natural_frequencies``), its limit without a
    bearing (k_b -> 0), sqrt(k_p (1/m_r + 1/rho_l))/2 pi, and the single mass sqrt(k_p/m_r)/2 pi.

    Parameters
    ----------
    pads : array_like, optional
        Pad stiffnesses, N/m^2.
    f : array_like, optional
        Frequency grid for the peak search, Hz.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from dataclasses import replace

    from ..parameters import Layer

    pads = np.asarray(pads, dtype=float)
    fig, axes = _subplots(1, 2, sharey=True)
    for ax, support in zip(axes, SUPPORTS):
        base = paper_track(support, "rail_pad")
        mr, rl = base.rail.mass_per_length, base.mass
        peak, upper = [], []
        for kp in pads:
            tr = replace(base, pad=Layer(kp, base.pad.loss_factor))
            peak.append(f[np.argmax(_track.pad_force_transmissibility(tr, f))])
            upper.append(_explorer.two_mass_natural_frequencies(tr)[1])
        mn = pads / 1e6
        ax.plot(mn, upper, color="C0", label="upper two-mass frequency (undamped)")
        ax.plot(mn, np.sqrt(pads * (1 / mr + 1 / rl)) / (2 * np.pi), color="C1", ls="--",
                label=r"no bearing, $k_b\to0$: $\sqrt{k_p(1/m_r+1/\rho_l)}/2\pi$")
        ax.plot(mn, np.sqrt(pads / mr) / (2 * np.pi), color="C2", ls=":",
                label=r"single mass $\sqrt{k_p/m_r}/2\pi$")
        ax.plot(mn, peak, "o", color="k", ms=3.5, label="peak of $|F_{pad}|/F$ (damped)")
        for fastener in FASTENERS:
            ax.axvline(FASTENERS[fastener]["pad"] / 1e6, color="0.6", lw=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xticks([10, 20, 50, 100, 200, 400], ["10", "20", "50", "100", "200", "400"])
        ax.set_yticks([60, 100, 200, 400], ["60", "100", "200", "400"])
        ax.minorticks_off()
        ax.set_xlabel("pad stiffness $k_p$ (MN/m²); grey: the paper's 20 and 100 MN/m²")
        ax.set_ylabel("frequency (Hz)")
        ax.set_title(f"{SUPPORTS[support]['label']}, $\\rho_l$ = {rl:g} kg/m, "
                     f"$k_b$ = {base.bearing.stiffness / 1e6:g} MN/m²")
    axes[0].legend(loc="upper left")
    return fig


def band_edges(track: Track, f):
    """Where Re k_f - m_r omega^2 changes sign: the edges of the bands where no wave travels.

    k^4 of Eq. (8) is (m_r omega^2 - k_f)/E_r I_r: a wave travels along the rail where its real
    part is positive, m_r omega^2 > Re k_f; where Re k_f - m_r omega^2 > 0 the response is a near
    field that decays over a length of the order of (4 E_r I_r/(Re k_f - m_r omega^2))^(1/4).

    Parameters
    ----------
    track : Track
        The track.
    f : array_like
        Frequency grid, Hz (ascending).

    Returns
    -------
    edges : numpy.ndarray
        The grid frequencies (Hz) just below each sign change.
    g : numpy.ndarray
        Re k_f - m_r omega^2 on the grid, N/m^2.
    """
    f = np.asarray(f, dtype=float)
    g = (_track.foundation_stiffness(track, f).real
         - track.rail.mass_per_length * (2 * np.pi * f) ** 2)
    return f[np.flatnonzero(np.sign(g[1:]) != np.sign(g[:-1]))], g
