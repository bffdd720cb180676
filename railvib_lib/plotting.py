"""One plotting style for every figure of the course, and the paper's figures.

The notebooks draw with these functions and ``python -m railvib_lib.figures``
saves the same figures to ``figures/``, so a figure is never copied by hand.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

import numpy as np

from . import track as _track
from .parameters import FASTENERS, SUPPORTS, Track, paper_track

__all__ = [
    "STYLE",
    "apply_style",
    "frequency_axes",
    "track_label",
    "line_style",
    "fig2",
    "fig3",
    "fig5",
    "model_sketch",
    "save_figure",
    "PAPER_FREQUENCIES",
]

#: rcParams used for every course figure.
STYLE = {
    "figure.figsize": (7.0, 4.2),
    "figure.dpi": 100,
    "savefig.dpi": 150,
    "axes.grid": True,
    "grid.alpha": 0.35,
    "grid.linestyle": ":",
    "axes.spines.top": False,
    "axes.spines.right": False,
    "legend.fontsize": 8,
    "legend.frameon": False,
    "font.size": 10,
    "axes.titlesize": 10,
    "lines.linewidth": 1.6,
    "svg.hashsalt": "railvib",
}

#: Frequency grid of the paper's figures: 1-600 Hz, log-spaced, Hz.
# a preset: read-only (immutable memory: not even setflags(write=True) unlocks it), so no one
# changes it for the session
PAPER_FREQUENCIES = np.frombuffer(np.geomspace(1.0, 600.0, 1500).tobytes(), dtype=float)

_FASTENER_STYLE = {"rail_pad": "-", "super_elastic": "--"}
_QUANTITY_COLOUR = {"pad": "C0", "infrastructure": "C3"}


def apply_style() -> None:
    """Set the course's matplotlib rcParams (idempotent)."""
    matplotlib.rcParams.update(STYLE)


def frequency_axes(ax, ylabel: str, *, logx: bool = True, logy: bool = True, fmin=1.0, fmax=600.0, title=None):
    """Label an axis as a frequency response: frequency in Hz on x.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    ylabel : str
        The y label, with its unit, e.g. ``"T_F (-)"``.
    logx, logy : bool
        Logarithmic axes (log-frequency as the paper's figures).
    fmin, fmax : float
        Frequency limits, Hz.
    title : str, optional
        Panel title.
    """
    if logx:
        ax.set_xscale("log")
    if logy:
        ax.set_yscale("log")
    ax.set_xlim(fmin, fmax)
    ax.set_xlabel("frequency $f$ (Hz)")
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    return ax


def track_label(track: Track) -> str:
    """Legend text naming a track: its name, or its pad and support stiffness."""
    if track.name:
        return track.name
    return f"$k_p$={track.pad.stiffness / 1e6:g} MN/m², $\\rho_l$={track.mass:g} kg/m, $k_b$={track.bearing.stiffness / 1e6:g} MN/m²"


def line_style(fastener: str, quantity: str = "pad") -> dict:
    """Line style of a paper track: solid rail pad, dashed super-elastic; colour by quantity."""
    return {"linestyle": _FASTENER_STYLE[fastener], "color": _QUANTITY_COLOUR[quantity]}


def _subplots(ncols, **kw):
    import matplotlib.pyplot as plt

    apply_style()
    return plt.subplots(1, ncols, figsize=(6.2 * ncols, 4.2), constrained_layout=True, **kw)


def fig2(f=PAPER_FREQUENCIES):
    """The paper's Fig. 2: force transmissibility to the rail support and the infrastructure.

    Panel (a) booted-sleeper track, (b) floating-slab track; in each, the rail
    pad (k_p = 100 MN/m^2, solid) and the super-elastic fastener (20 MN/m^2,
    dashed); blue the force through the pad, red the force into the
    infrastructure T_F (Eqs. 12-13).

    Parameters
    ----------
    f : array_like, optional
        Frequencies, Hz.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = _subplots(2, sharey=True)
    for ax, (panel, support) in zip(axes, zip("ab", SUPPORTS)):
        for fastener in FASTENERS:
            t = paper_track(support, fastener)
            lab = FASTENERS[fastener]["label"]
            ax.plot(f, _track.pad_force_transmissibility(t, f), label=f"to pad, {lab}", **line_style(fastener, "pad"))
            ax.plot(
                f,
                _track.force_transmissibility(t, f),
                label=f"to infrastructure, {lab}",
                **line_style(fastener, "infrastructure"),
            )
        fn = _track.natural_frequency(paper_track(support))
        ax.axvline(fn, color="0.5", lw=0.8)
        ax.text(fn * 1.05, 0.02, f"$f_n$ = {fn:.1f} Hz", color="0.35", fontsize=8)
        ax.axhline(1.0, color="0.5", lw=0.8)
        frequency_axes(ax, "force transmissibility (–)", title=f"({panel}) {SUPPORTS[support]['label']} track")
        ax.set_ylim(1e-3, 10)
    axes[0].legend(loc="lower left")
    return fig


def fig3(f=PAPER_FREQUENCIES, z=(0.0, 1.0, 2.0, 4.0), support="booted_sleeper"):
    """The paper's Fig. 3: force into the infrastructure per metre at several z.

    T_F(z) = |k_b X_s(z)|/F (1/m) at z = 0, 1, 2, 4 m from the load, for the
    booted-sleeper track with (a) the rail pad and (b) the super-elastic fastener.

    Parameters
    ----------
    f : array_like, optional
        Frequencies, Hz.
    z : sequence of float, optional
        Distances from the load, m.
    support : str, optional
        ``"booted_sleeper"`` (the paper) or ``"floating_slab"``.

    Returns
    -------
    matplotlib.figure.Figure
    """
    z = np.asarray(z, dtype=float)
    fig, axes = _subplots(2, sharey=True)
    for ax, panel, fastener in zip(axes, "ab", FASTENERS):
        t = paper_track(support, fastener)
        dens = _track.force_transmissibility_density(t, f, z)
        for j, zj in enumerate(z):
            ax.plot(f, dens[:, j], color=f"C{j}", label=f"z = {zj:g} m")
        kp = FASTENERS[fastener]["pad"] / 1e6
        frequency_axes(
            ax,
            "force to infrastructure per metre $T_F(z)$ (1/m)",
            title=f"({panel}) {SUPPORTS[support]['label']}, {FASTENERS[fastener]['label']}, $k_p$ = {kp:g} MN/m²",
        )
        ax.set_ylim(1e-6, 3)
    axes[0].legend(loc="lower left")
    return fig


def fig5(f=PAPER_FREQUENCIES, wheel=None, roughness=1e-6):
    """The paper's Fig. 5: wheel/rail force and force into the infrastructure for 1 um roughness.

    Panel (a) booted-sleeper track, (b) floating-slab track. Solid: wheel/rail
    force with the rail pad; dashed: with the super-elastic fastener;
    dash-dot: force into the infrastructure with the rail pad; dotted: with
    the super-elastic fastener (the paper's line styles). Eqs. (17) and (12).

    Parameters
    ----------
    f : array_like, optional
        Frequencies, Hz.
    wheel : Wheel, optional
        Defaults to :data:`railvib_lib.PAPER_WHEEL`.
    roughness : float, optional
        Roughness amplitude, m.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from .wheel import PAPER_WHEEL, interaction_force, transmitted_force

    wheel = PAPER_WHEEL if wheel is None else wheel
    styles = {
        ("wheel/rail", "rail_pad"): dict(linestyle="-", color="C0"),
        ("wheel/rail", "super_elastic"): dict(linestyle="--", color="C0"),
        ("infrastructure", "rail_pad"): dict(linestyle="-.", color="C3"),
        ("infrastructure", "super_elastic"): dict(linestyle=":", color="C3", linewidth=2.0),
    }
    fig, axes = _subplots(2, sharey=True)
    for ax, panel, support in zip(axes, "ab", SUPPORTS):
        for fastener in FASTENERS:
            t = paper_track(support, fastener)
            lab = FASTENERS[fastener]["label"]
            ax.plot(f, np.abs(interaction_force(t, wheel, f, roughness)), label=f"wheel/rail, {lab}",
                    **styles["wheel/rail", fastener])
        for fastener in FASTENERS:
            t = paper_track(support, fastener)
            lab = FASTENERS[fastener]["label"]
            ax.plot(f, transmitted_force(t, wheel, f, roughness), label=f"infrastructure, {lab}",
                    **styles["infrastructure", fastener])
        frequency_axes(ax, f"force for {roughness * 1e6:g} µm roughness (N)",
                       title=f"({panel}) {SUPPORTS[support]['label']} track")
        ax.set_ylim(1e-2, 3e3)
    axes[0].legend(loc="upper left")
    return fig


def model_sketch():
    """A sketch of the paper's Fig. 1: rail, pad, mass layer, bearing, and the load.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import FancyArrowPatch, Rectangle

    apply_style()
    fig, ax = plt.subplots(figsize=(7.0, 3.6), constrained_layout=True)
    ax.set_axis_off()
    x0, x1 = 0.0, 10.0

    zigzag = 0.12 * np.array([0, 0, 1, -1, 1, -1, 1, -1, 1, -1, 1, 0, 0])

    def springs(y_top, y_bot, colour, label):
        """A row of springs, each with a dashpot beside it (the loss factor)."""
        h = y_top - y_bot
        for x in np.linspace(x0 + 0.5, x1 - 0.5, 12):
            ax.plot(x + zigzag, np.linspace(y_bot, y_top, 13), color=colour, lw=1.0)
            xd = x + 0.3
            ax.plot([xd, xd], [y_bot, y_bot + 0.4 * h], color=colour, lw=0.8)
            ax.plot([xd - 0.07, xd + 0.07], [y_bot + 0.4 * h] * 2, color=colour, lw=0.8)
            ax.plot([xd, xd], [y_bot + 0.55 * h, y_top], color=colour, lw=0.8)
            ax.plot([xd - 0.1, xd - 0.1, xd + 0.1, xd + 0.1],
                    [y_bot + 0.3 * h, y_bot + 0.55 * h, y_bot + 0.55 * h, y_bot + 0.3 * h], color=colour, lw=0.8)
        ax.text(x1 + 0.2, 0.5 * (y_top + y_bot), label, va="center", fontsize=9)

    # rail (Euler beam)
    ax.add_patch(Rectangle((x0, 3.0), x1 - x0, 0.25, color="0.25"))
    ax.text(x1 + 0.2, 3.12, r"rail: $E_r I_r$, $\rho_r A_r$ (Euler beam)", va="center", fontsize=9)
    springs(3.0, 2.0, "C0", r"pad / fastener: $k_p(1+i\eta)$ per metre")
    # mass layer
    ax.add_patch(Rectangle((x0, 1.6), x1 - x0, 0.4, color="C2", alpha=0.6))
    ax.text(x1 + 0.2, 1.8, r"sleeper / slab: $\rho_l$ (kg/m)", va="center", fontsize=9)
    springs(1.6, 0.6, "C3", r"boot / bearing: $k_b(1+i\eta)$ per metre")
    # ground
    ax.plot([x0, x1], [0.6, 0.6], color="k", lw=1.2)
    for x in np.linspace(x0, x1, 30):
        ax.plot([x, x - 0.2], [0.6, 0.4], color="k", lw=0.6)
    ax.text(x1 + 0.2, 0.5, "infrastructure (rigid)", va="center", fontsize=9)
    # load and axes
    xm = 0.5 * (x0 + x1)
    ax.add_patch(FancyArrowPatch((xm, 4.3), (xm, 3.3), arrowstyle="-|>", mutation_scale=15, color="k"))
    ax.text(xm + 0.15, 4.0, r"$F e^{i\omega t}$ at $z = 0$", fontsize=10)
    ax.add_patch(FancyArrowPatch((0.3, 4.4), (1.6, 4.4), arrowstyle="-|>", mutation_scale=10, color="0.3"))
    ax.text(1.7, 4.35, "$z$", fontsize=10)
    ax.add_patch(FancyArrowPatch((0.3, 4.4), (0.3, 3.6), arrowstyle="-|>", mutation_scale=10, color="0.3"))
    ax.text(0.4, 3.6, "$x$ (down +)", fontsize=9)
    ax.set_xlim(-0.2, 16.5)
    ax.set_ylim(0.2, 4.6)
    ax.set_title("Fig. 1 — the continuously supported track model (per rail)")
    return fig


def save_figure(fig, stem: str, out_dir="figures") -> list:
    """Save a figure as PNG and PDF, reproducibly (no time stamps in the files).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    stem : str
        File name without extension, e.g. ``"fig2_force_transmissibility"``.
    out_dir : str or pathlib.Path
        Output folder, created if needed.

    Returns
    -------
    list of pathlib.Path
        The files written.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for ext, meta in (("png", {"Software": None}), ("pdf", {"Creator": None, "Producer": None, "CreationDate": None})):
        p = out / f"{stem}.{ext}"
        fig.savefig(p, metadata=meta)
        paths.append(p)
    return paths
