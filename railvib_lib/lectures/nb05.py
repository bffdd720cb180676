"""Figures and readouts of lecture 05 (the pad-stiffness explorer, Figs. 2 and 5).

Every figure here is a :class:`matplotlib.figure.Figure` on an Agg canvas, outside pyplot: show
it as a plain PNG with :func:`show` (it is then the same under any backend, and stored in the
notebook as an image). Everything is computed from the library's public functions; nothing here holds an
exercise's answer. Frequencies are in Hz, stiffnesses per metre of one rail in N/m^2 (the
arguments named ``*_mn`` in MN/m^2), masses in kg per metre of rail.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from matplotlib.ticker import FuncFormatter, NullLocator

from .. import plotting as _plotting
from .. import track as _track
from ..explorer import as_image, track_peaks
from ..parameters import CHN60, FASTENERS, SUPPORTS, Layer, Track, paper_track

__all__ = ["show", "readout", "booted", "mixed_mode_limit", "bending_figure", "peak_sweep_figure",
           "mass_sweep_figure", "window_figure"]

_ETA = 0.25  # the paper's loss factor of both layers
_plain = FuncFormatter(lambda value, _pos: f"{value:g}")


def _figure(ncols=2, width=4.6, height=3.8):
    """A figure on an Agg canvas, outside pyplot (the same under any backend)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    _plotting.apply_style()
    fig = Figure(figsize=(width * ncols, height), layout="constrained")
    FigureCanvasAgg(fig)
    return fig, np.atleast_1d(fig.subplots(1, ncols))


def _plain_log_ticks(ax, xticks=None, yticks=None):
    """Log axes with plain numbers (1, 2, 5, 10, ...) as ticks."""
    for axis, ticks in ((ax.xaxis, xticks), (ax.yaxis, yticks)):
        if ticks is not None:
            axis.set_ticks(ticks)
            axis.set_major_formatter(_plain)
            axis.set_minor_locator(NullLocator())


def show(fig):
    """Display a figure as a plain PNG (an image output, under any backend)."""
    from IPython.display import display

    display(as_image(fig))


def readout(explorer):
    """Print the explorer's readout as text, so that its numbers are stored with the notebook.

    The same rows as the widget's readout (its labels in plain text): the controls, the peaks
    with their estimates, and the rail-noise change and decay rate.

    Parameters
    ----------
    explorer : railvib_lib.explorer.Explorer
        The live explorer; its controls (k_p and k_b in MN/m^2, rho_l in kg/m), its
        :meth:`~railvib_lib.explorer.Explorer.peak_frequencies` (Hz) and its
        :meth:`~railvib_lib.explorer.Explorer.decay_numbers` are printed.
    """
    p, ctl, d = explorer.peak_frequencies(), explorer.controls, explorer.decay_numbers()
    print(f"k_p = {ctl['pad_stiffness'].value:.1f} MN/m², {ctl['support'].value}: "
          f"rho_l = {ctl['mass'].value:.0f} kg/m, "
          f"k_b = {ctl['bearing_stiffness'].value:.1f} MN/m², eta = {ctl['loss_factor'].value:.2f}")
    print(f"  pad-force peak {p['pad']:6.1f} Hz | two-mass (upper) {p['two_mass_estimate']:6.1f} Hz"
          f" | sleeper held still sqrt(k_p/m_r)/2pi {p['pad_estimate']:6.1f} Hz")
    if abs(p["pad_highest"] / p["pad"] - 1) > 0.01:  # the lower mode's peak is the higher one
        print(f"  (highest |F_pad/F| at {p['pad_highest']:.1f} Hz: the lower mode, "
              f"two-mass (lower) {p['two_mass_lower']:.1f} Hz)")
    print(f"  T_F peak       {p['infrastructure']:6.1f} Hz | two-mass (lower) "
          f"{p['two_mass_lower']:6.1f} Hz | "
          f"sleeper alone sqrt(k_b/rho_l)/2pi {p['mass_spring_estimate']:6.1f} Hz")
    wheel = f"{p['wheel_rail']:6.1f} Hz" if np.isfinite(p["wheel_rail"]) else "none above 30 Hz"
    print(f"  wheel/rail peak {wheel}")
    print(f"  rail noise change {round(d['noise_change'], 1) + 0.0:+.1f} dB (vs the paper's rail pad, "
          f"ISO 3095 roughness) | track decay at 500 Hz {d['tdr_500']:.2f} dB/m")


def booted(kp, mass=None, eta=_ETA, support="booted_sleeper", rail=CHN60) -> Track:
    """One of the paper's supports with any pad: k_p in N/m^2, rho_l in kg/m (default the preset's)."""
    preset = SUPPORTS[support]
    mass = preset["mass"] if mass is None else mass
    return Track(rail, Layer(float(kp), eta), float(mass), Layer(preset["bearing"], eta))


def _mixed(kp_mn, support):
    """True where the lower mode's pad-force peak is the higher one (the readout's extra line)."""
    p = track_peaks(booted(kp_mn * 1e6, support=support))
    return abs(p["pad_highest"] / p["pad"] - 1) > 0.01


def mixed_mode_limit(support="booted_sleeper", lo=5.0, hi=20.0, n=30):
    """The stiffest pad (MN/m^2) up to which the lower mode's pad-force peak is the higher one.

    Bisection on the explorer's own peak finder (:func:`railvib_lib.explorer.track_peaks`),
    assuming one change between ``lo`` and ``hi``. Returns NaN if the lower mode's peak is
    not the higher one at ``lo`` (as on the floating slab).
    """
    if not _mixed(lo, support):
        return float("nan")
    for _ in range(n):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if _mixed(mid, support) else (lo, mid)
    return 0.5 * (lo + hi)


def bending_figure(factors=(0.25, 1.0, 4.0), f=None):
    """The rail-bending test: the rail's receptance moves with E_r, the force through the pad does not.

    The paper's booted-sleeper track with the rail pad and the assumed E_r scaled by each factor.
    Left: |X_r(0)/F| (nm/N, Eqs. 9-10). Right: |F_pad/F| (-, Fig. 2): the three curves lie on
    top of each other.

    Parameters
    ----------
    factors : sequence of float
        Factors on E_r.
    f : array_like, optional
        Frequencies, Hz; default 2-600 Hz, log-spaced.

    Returns
    -------
    matplotlib.figure.Figure
    """
    f = np.geomspace(2.0, 600.0, 800) if f is None else np.asarray(f, dtype=float)
    base = paper_track("booted_sleeper", "rail_pad")
    fig, (left, right) = _figure()
    styles = ("-", "--", ":")
    widths = (3.5, 2.0, 1.5)
    for i, factor in enumerate(factors):
        rail = replace(base.rail, youngs_modulus=factor * base.rail.youngs_modulus)
        track = replace(base, rail=rail)
        label = f"$E_r$ × {factor:g}"
        style = dict(linestyle=styles[i % 3], linewidth=widths[i % 3], color=f"C{i}", label=label)
        left.plot(f, np.abs(_track.rail_receptance(track, f)) * 1e9, **style)
        right.plot(f, _track.pad_force_transmissibility(track, f), **style)
    _plotting.frequency_axes(left, "rail receptance $|X_r(0)/F|$ (nm/N)", fmin=f[0], fmax=f[-1],
                             title="the rail's deflection: moves with $E_r$")
    _plotting.frequency_axes(right, "force through the pad $|F_{pad}/F|$ (–)", fmin=f[0],
                             fmax=f[-1], title="the force through the pad: does not")
    for ax in (left, right):
        _plain_log_ticks(ax, xticks=[2, 5, 10, 20, 50, 100, 200, 500])
        ax.legend(loc="lower left", fontsize=9)
    _plain_log_ticks(left, yticks=[1, 2, 5, 10, 20, 50])
    _plain_log_ticks(right, yticks=[0.01, 0.1, 1, 5])
    return fig


def peak_sweep_figure(pads_mn=None):
    """The readout's quantities against the pad stiffness.

    Left, the booted sleeper (η = 0.25 on both layers): the pad-force peak of the upper mode
    (dots), the upper two-mass frequency (line), sqrt(k_p/m_r)/2pi (dotted); the T_F peak (red
    dots), the lower two-mass frequency (red line) and sqrt(k_b/rho_l)/2pi (red dotted); open
    circles where the highest |F_pad/F| is the lower mode's. Right, both supports: the
    pad-force peak and the upper two-mass frequency divided by sqrt(k_p/m_r)/2pi, i.e. how
    far the single-mass estimate is low. The paper's two pads are marked (grey).

    Parameters
    ----------
    pads_mn : array_like, optional
        Pad stiffnesses, MN/m^2; default 41 log-spaced over the slider's 5-500 MN/m^2.

    Returns
    -------
    matplotlib.figure.Figure
    """
    pads = np.geomspace(5.0, 500.0, 41) if pads_mn is None else np.asarray(pads_mn, dtype=float)
    fig, (ax, ratio) = _figure(width=4.8, height=4.2)
    for support, colour in (("booted_sleeper", "C0"), ("floating_slab", "C1")):
        p = [track_peaks(booted(kp * 1e6, support=support)) for kp in pads]
        get = {key: np.array([q[key] for q in p]) for key in p[0]}
        name = SUPPORTS[support]["label"]
        ratio.plot(pads, get["two_mass_estimate"] / get["pad_estimate"], "-", color=colour,
                   label=f"two-mass (upper), {name}")
        ratio.plot(pads, get["pad"] / get["pad_estimate"], "o", color=colour, ms=3.5,
                   label=f"pad-force peak, {name}")
        if support != "booted_sleeper":
            continue
        ax.plot(pads, get["two_mass_estimate"], "C0-", label="two-mass, upper (undamped)")
        ax.plot(pads, get["pad"], "C0o", ms=3.5, label="pad-force peak")
        ax.plot(pads, get["pad_estimate"], "C0:", linewidth=2,
                label=r"sleeper held still $\sqrt{k_p/m_r}/2\pi$")
        mixed = np.abs(get["pad_highest"] / get["pad"] - 1) > 0.01
        if mixed.any():
            ax.plot(pads[mixed], get["pad_highest"][mixed], "o", mfc="none", mec="C0", ms=7,
                    label="highest $|F_{pad}/F|$: the lower mode")
        ax.plot(pads, get["two_mass_lower"], "C3-", label="two-mass, lower (undamped)")
        ax.plot(pads, get["infrastructure"], "C3o", ms=3.5, label="$T_F$ peak")
        ax.plot(pads, get["mass_spring_estimate"], "C3:", linewidth=2,
                label=r"$\sqrt{k_b/\rho_l}/2\pi$")
    ratio.axhline(1.0, color="C0", linestyle=":", linewidth=2)
    for a in (ax, ratio):
        for fastener in FASTENERS:
            a.axvline(FASTENERS[fastener]["pad"] / 1e6, color="0.6", linewidth=0.8)
        a.set_xscale("log")
        a.set_xlim(pads[0], pads[-1])
        a.set_xlabel("pad stiffness $k_p$ (MN/m²); grey: the paper's 20 and 100")
        _plain_log_ticks(a, xticks=[5, 10, 20, 50, 100, 200, 500])
    ax.set_yscale("log")
    ax.set_ylim(20.0, 600.0)
    _plain_log_ticks(ax, yticks=[20, 50, 100, 200, 500])
    ax.set_ylabel("frequency (Hz)")
    ax.set_title("booted sleeper: the peaks and the estimates")
    ratio.set_ylim(0.95, 1.35)
    ratio.set_ylabel(r"frequency / $\sqrt{k_p/m_r}/2\pi$ (–)")
    ratio.set_title(r"how far $\sqrt{k_p/m_r}/2\pi$ is low")
    ax.legend(loc="upper left", fontsize=7.5)
    ratio.legend(loc="upper right", fontsize=8)
    return fig


def mass_sweep_figure(masses=None, kp=FASTENERS["rail_pad"]["pad"]):
    """The mass test: the pad-force peak against the mass layer's rho_l (booted sleeper's boot).

    The pad-force peak (dots), the upper two-mass frequency (line) and sqrt(k_p/m_r)/2pi
    (dotted, no rho_l in it: the limit of an infinitely heavy mass layer), for the paper's rail
    pad on the booted sleeper's boot (25 MN/m^2), η = 0.25.

    Parameters
    ----------
    masses : array_like, optional
        rho_l, kg/m; default 40 log-spaced over the explorer's slider, 50-5,000 kg/m.
    kp : float, optional
        The pad, N/m^2.

    Returns
    -------
    matplotlib.figure.Figure
    """
    masses = np.geomspace(50.0, 5000.0, 40) if masses is None else np.asarray(masses, dtype=float)
    p = [track_peaks(booted(kp, mass=m)) for m in masses]
    fig, (ax,) = _figure(ncols=1, width=7.0, height=3.6)
    ax.plot(masses, [q["two_mass_estimate"] for q in p], "C0-", label="two-mass, upper (undamped)")
    ax.plot(masses, [q["pad"] for q in p], "C0o", ms=4, label="pad-force peak")
    ax.plot(masses, [q["pad_estimate"] for q in p], "C0:", linewidth=2,
            label=r"sleeper held still $\sqrt{k_p/m_r}/2\pi$")
    for support in SUPPORTS:
        ax.axvline(SUPPORTS[support]["mass"], color="0.6", linewidth=0.8)
    ax.set_xscale("log")
    ax.set_xlim(masses[0], masses[-1])
    ax.set_xlabel(r"mass layer $\rho_l$ (kg/m); grey: the paper's 300 and 1000")
    ax.set_ylabel("frequency (Hz)")
    ax.set_title(f"$k_p$ = {kp / 1e6:g} MN/m² on the booted sleeper's boot (25 MN/m²)")
    _plain_log_ticks(ax, xticks=[50, 100, 200, 500, 1000, 2000, 5000])
    ax.legend(loc="upper right", fontsize=9)
    return fig


def window_figure(pads_mn, reduction_db, deflection_mm, reduction_min=15.0, deflection_max=3.5):
    """The design window of a pad: less wheel/rail force against more static deflection.

    Only draws what it is given (the lecture computes the curves).

    Parameters
    ----------
    pads_mn : array_like
        Pad stiffnesses, MN/m^2.
    reduction_db : array_like
        Wheel/rail force reduction at one frequency against a reference pad, dB.
    deflection_mm : array_like
        Static rail deflection under the wheel load, mm.
    reduction_min, deflection_max : float
        The limits, dB and mm.

    Returns
    -------
    matplotlib.figure.Figure
    """
    pads = np.asarray(pads_mn, dtype=float)
    red, sink = np.asarray(reduction_db, dtype=float), np.asarray(deflection_mm, dtype=float)
    ok = (red >= reduction_min) & (sink <= deflection_max)
    fig, (left, right) = _figure(width=4.4, height=3.5)
    for ax, y, limit, label, text in (
            (left, red, reduction_min, "less wheel/rail force at 100 Hz (dB)", "at least"),
            (right, sink, deflection_max, "static deflection, 100 kN (mm)", "at most")):
        ax.plot(pads, y, "C0-")
        ax.axhline(limit, color="C3", linestyle="--", label=f"{text} {limit:g}")
        if ok.any():
            ax.axvspan(pads[ok][0], pads[ok][-1], color="C2", alpha=0.2, label="both limits met")
        ax.set_xlabel("pad stiffness $k_p$ (MN/m²)")
        ax.set_ylabel(label)
        ax.set_xlim(pads[0], pads[-1])
        ax.legend(loc="best", fontsize=9)
    left.set_title("the gain: force reduction against the rail pad")
    right.set_title("the price: the rail sinks further")
    return fig
