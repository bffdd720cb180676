"""The explorer's plain figure for a few pads at once: for reading without a kernel."""

from __future__ import annotations

import numpy as np

from ..modes import DEFAULT_FREQUENCIES, curves, track_peaks
from ..parameters import CHN60, PAPER_LOSS_FACTOR, SUPPORTS, Layer, Track
from ..plotting import apply_style, frequency_axes
from ..wheel import PAPER_WHEEL
from .figure import _plain_axes

__all__ = ["static_figure", "as_image"]

#: The plain figure's size, inches.
STATIC_SIZE = (8.2, 5.4)


def _track(rail, kp, mass, kb, eta, name="") -> Track:
    return Track(rail, Layer(kp, eta), mass, Layer(kb, eta), name=name)


def static_figure(pads=(100e6, 20e6), support="booted_sleeper", f=None, wheel=PAPER_WHEEL,
                  rail=CHN60, loss_factor=PAPER_LOSS_FACTOR):
    """The explorer's figure for a few pad stiffnesses at once, drawn once (no widgets).

    For reading without a kernel (GitHub, the HTML export): the same curves as
    :class:`Explorer`, one line style per pad (solid, dashed, dash-dotted),
    dots at the peaks, and at each pad the single-mass estimate
    sqrt(k_p/m_r)/2pi (dotted) and the two-mass estimate (dash-dotted, grey).

    Parameters
    ----------
    pads : sequence of float
        Pad stiffnesses k_p, N/m^2; default the paper's rail pad and super-elastic fastener.
    support : {"booted_sleeper", "floating_slab"}
        The paper's support (rho_l, k_b).
    f : array_like, optional
        Frequencies in Hz; default :data:`DEFAULT_FREQUENCIES`.
    wheel : Wheel, optional
    rail : Rail, optional
        Default CHN60 with the assumed E = 2.1e11 Pa, rho = 7850 kg/m^3.
    loss_factor : float, optional
        Of both layers; default the paper's 0.25.

    Returns
    -------
    matplotlib.figure.Figure
        On an Agg canvas, outside pyplot (so it is the same under any backend);
        show it with :func:`as_image`.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    apply_style()
    f = DEFAULT_FREQUENCIES if f is None else np.asarray(f, dtype=float)
    preset = SUPPORTS[support]
    fig = Figure(figsize=STATIC_SIZE, layout="constrained")
    FigureCanvasAgg(fig)
    ax1, ax2 = fig.subplots(1, 2)
    styles = ("-", "--", "-.", ":")
    ax1.axhline(1.0, color="0.5", linewidth=0.8)
    for i, kp in enumerate(pads):
        track = _track(rail, kp, preset["mass"], preset["bearing"], loss_factor)
        c = curves(track, f, wheel)
        p = track_peaks(track, f, wheel, curves_=c)
        ls = styles[i % len(styles)]
        tag = f"$k_p$ = {kp / 1e6:g} MN/m²"
        ax1.plot(f, c["pad"], "C0", linestyle=ls, label=f"to the pad, {tag}")
        ax1.plot(f, c["infrastructure"], "C3", linestyle=ls, label=f"to the infrastructure $T_F$, {tag}")
        ax2.plot(f, c["wheel_rail"], "C0", linestyle=ls, label=f"wheel/rail force, {tag}")
        ax2.plot(f, c["transmitted"], "C3", linestyle=ls, label=f"into the infrastructure, {tag}")
        for ax, name in ((ax1, "pad"), (ax1, "infrastructure"), (ax2, "wheel_rail")):
            if np.isfinite(p[name]):
                ax.plot([p[name]], [np.interp(p[name], f, c[name])], "o", ms=6,
                        color="C0" if name != "infrastructure" else "C3")
        ax1.axvline(p["pad_estimate"], color="C0", linestyle=":", linewidth=1.2,
                    label=r"$\sqrt{k_p/m_r}/2\pi$" if i == 0 else None)
        ax1.axvline(p["two_mass_estimate"], color="0.3", linestyle="-.", linewidth=1.0,
                    label="two-mass, upper (undamped)" if i == 0 else None)
    frequency_axes(ax1, "force transmissibility (–)", fmin=f[0], fmax=f[-1],
                   title=f"force transmissibility (Fig. 2), {preset['label']}\nthrough the pad and into the infrastructure")
    frequency_axes(ax2, "force for 1 µm roughness (N)", fmin=f[0], fmax=f[-1],
                   title="forces for a 1 µm roughness (Fig. 5)\nmoving under a standing wheel")
    ax1.set_ylim(1e-3, 20)
    ax2.set_ylim(1e-2, 3e3)
    for ax in (ax1, ax2):
        _plain_axes(ax, [t for t in (1, 2, 5, 10, 20, 50, 100, 200, 500) if f[0] <= t <= f[-1]])
    handles, labels = ax1.get_legend_handles_labels()
    order = sorted(range(len(labels)), key=lambda j: labels[j].startswith(("$", "two")))
    right = ax2.get_legend_handles_labels()
    # one legend below the panels, where no curve runs: the left panel's entries (estimates last),
    # then the right panel's
    fig.legend([*(handles[j] for j in order), *right[0]],
               [*(f"left: {labels[j]}" for j in order), *(f"right: {x}" for x in right[1])],
               loc="outside lower center", ncol=2, fontsize=7.5, frameon=True, edgecolor="0.85")
    return fig


def as_image(fig, dpi=100):
    """A figure as an ``IPython.display.Image`` (PNG): a plain image in any notebook, HTML or GitHub."""
    import io

    from IPython.display import Image

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    return Image(data=buf.getvalue(), format="png")
