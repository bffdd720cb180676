"""The explorer's matplotlib figure: the static layer the browser draws the live curves over.

matplotlib draws what the controls do not move (axes, ticks, titles, legends, the paper's grey
curves) once, as a PNG; the browser draws the live curves over it
(:mod:`railvib_lib.explorer.live_curves`) at pixel positions this module gives it, read off
matplotlib's own transforms. The same figure, with the live curves drawn by matplotlib too, is
the plain picture for readers without a kernel (:meth:`ExplorerFigure.snapshot_png`).
"""

from __future__ import annotations

import io

import numpy as np

from ..bands import third_octave_bands
from ..parameters import FASTENERS

__all__ = ["FIGURE_SIZE", "ExplorerFigure", "LIVE_STYLE"]

#: The explorer's figure, inches at 100 dpi: 820 x 420 px (the legend below the panels); it
#: fits JupyterLab's notebook column at 1,280 px with the file browser open.
FIGURE_SIZE = (8.2, 4.2)
#: The background's pixels per CSS pixel: sharp on a high-density screen too.
BACKGROUND_SCALE = 2

#: The live artists: (panel, colour, line width in px, dash pattern in px) by name.
LIVE_STYLE = {
    "pad": (0, "C0", 2.0, ()), "infrastructure": (0, "C3", 2.0, ()),
    "wheel_rail": (1, "C0", 2.0, ()), "transmitted": (1, "C3", 2.0, ()),
    "decay": (2, "C0", 2.0, ()),
    "pad_estimate": (0, "C0", 1.6, (1.6, 2.6)), "two_mass_estimate": (0, "0.3", 1.4, (6, 2.5, 1.6, 2.5)),
    "mass_spring_estimate": (0, "C3", 1.6, (1.6, 2.6)),
}
_MPL_DASH = {(): "-", (1.6, 2.6): ":", (6, 2.5, 1.6, 2.5): "-."}
_BOX = dict(frameon=True, framealpha=1.0, facecolor="white", edgecolor="0.85", fontsize=8)
_TICKS = (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000)


def _plain_axes(ax, ticks):
    from matplotlib.ticker import FuncFormatter, NullLocator

    plain = FuncFormatter(lambda value, _pos: f"{value:g}")
    ax.set_xticks(ticks)
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_formatter(plain)
        axis.set_minor_locator(NullLocator())


class ExplorerFigure:
    """Two panels (Fig. 2; Fig. 5 or the decay rate) with their legends below them.

    Parameters
    ----------
    f : numpy.ndarray
        The forces' frequency grid, Hz.
    decay_f : numpy.ndarray
        The decay view's frequency grid, Hz.
    noise_bands : (float, float)
        The rail-noise bands (centres, Hz), shaded in the decay view.
    rail_loss_factor : float
        The rail's loss factor of the decay view (its title).

    Attributes
    ----------
    figure : matplotlib.figure.Figure
        On an Agg canvas, outside pyplot.
    references : dict
        The paper's grey curves: ``(panel, fastener, quantity)`` to a Line2D.
    live : dict
        The live artists (Line2D) by name, as :data:`LIVE_STYLE`, and ``"markers"``: a dict of
        the peaks' dots. Hidden, except in :meth:`snapshot_png`.
    """

    def __init__(self, f, decay_f, noise_bands, rail_loss_factor):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
        from matplotlib.lines import Line2D
        from matplotlib.patches import Patch

        from ..plotting import apply_style, frequency_axes

        apply_style()
        fig = Figure(figsize=FIGURE_SIZE, layout="constrained")
        FigureCanvasAgg(fig)
        left, right = fig.subplots(1, 2)
        self.figure = fig
        grey = {"color": "0.6", "linewidth": 1.0}
        nan, nan_d = np.full_like(f, np.nan), np.full_like(decay_f, np.nan)
        self.references = {}
        for panel, ax, qs in ((0, left, ("pad", "infrastructure")),
                              (1, right, ("wheel_rail", "transmitted"))):
            for fastener in FASTENERS:
                ls = "-" if fastener == "rail_pad" else "--"
                for q in qs:
                    self.references[panel, fastener, q] = ax.plot(f, nan, linestyle=ls, **grey)[0]
        left.axhline(1.0, color="0.5", linewidth=0.8)
        frequency_axes(left, "force transmissibility (–)", fmin=f[0], fmax=f[-1],
                       title="force transmissibility (Fig. 2)\nthrough the pad and into the infrastructure")
        frequency_axes(right, "force for 1 µm roughness (N)", fmin=f[0], fmax=f[-1],
                       title="forces for a 1 µm roughness (Fig. 5)\nmoving under a standing wheel")
        left.set_ylim(1e-3, 20)
        right.set_ylim(1e-2, 3e3)
        for ax in (left, right):
            _plain_axes(ax, [t for t in _TICKS if f[0] <= t <= f[-1]])
            ax.title.set_fontsize(9.5)
        self.live = {}
        for name, (panel, colour, width, dash) in LIVE_STYLE.items():
            if panel == 2:
                continue
            ax = (left, right)[panel]
            style = dict(color=colour, linewidth=width * 0.72, linestyle=_MPL_DASH[dash])
            if name.endswith("_estimate"):
                self.live[name] = ax.axvline(100.0, **style)
            else:
                self.live[name] = ax.plot(f, nan, **style)[0]
        self.live["markers"] = {name: (left if name != "wheel_rail" else right).plot(
            [], [], "o", color="C3" if name == "infrastructure" else "C0", ms=7)[0]
            for name in ("pad", "infrastructure", "wheel_rail")}

        def handle(name):
            line = self.live[name]
            return Line2D([], [], color=line.get_color(), linewidth=line.get_linewidth(),
                          linestyle=line.get_linestyle())

        rail_pad, super_elastic = Line2D([], [], **grey), Line2D([], [], linestyle="--", **grey)
        # one legend below the panels, where no curve runs, for each choice of the right panel;
        # its columns fill top to bottom: the left panel's curves, the right panel's, the estimates
        left_curves = [(handle("pad"), "left: to the pad"),
                       (handle("infrastructure"), "left: to the infrastructure $T_F$"),
                       (rail_pad, "grey: the paper's rail pad, same curves")]
        estimates = [(handle("pad_estimate"), r"left: $\sqrt{k_p/m_r}/2\pi$"),
                     (handle("two_mass_estimate"), "left: two-mass, upper (undamped)"),
                     (handle("mass_spring_estimate"), r"left: $\sqrt{k_b/\rho_l}/2\pi$")]
        entries = {"forces": [*left_curves, (handle("wheel_rail"), "right: wheel/rail force"),
                              (handle("transmitted"), "right: force into the infrastructure"),
                              (super_elastic, "grey dashed: the paper's super-elastic"), *estimates],
                   "decay": [*left_curves, (handle("pad"), "right: this track's decay rate"),
                             (Patch(color="0.93"), "right: the rail-noise bands"),
                             (super_elastic, "grey dashed: the paper's super-elastic"), *estimates]}
        self.legends = {"forces": fig.legend(*zip(*entries["forces"]), loc="outside lower center",
                                             ncol=3, **_BOX)}
        fig.draw_without_rendering()  # the constrained layout, once ...
        fig.set_layout_engine("none")  # ... and kept: the axes never move
        decay = fig.add_axes(right.get_position())
        self._decay_refs = {fastener: decay.plot(decay_f, nan_d, linestyle="-" if fastener == "rail_pad"
                                                 else "--", **grey)[0] for fastener in FASTENERS}
        _, lower, upper = third_octave_bands(*noise_bands)
        decay.axvspan(lower[0], upper[-1], color="0.93", zorder=-1)
        frequency_axes(decay, "track decay rate (dB/m)", fmin=decay_f[0], fmax=decay_f[-1],
                       title=f"track decay rate (EN 15461)\nrail loss factor {rail_loss_factor:g}")
        decay.set_ylim(0.05, 50)
        decay.title.set_fontsize(9.5)
        _plain_axes(decay, [100, 200, 500, 1000, 2000])  # (5,000, the edge, would be cut off)
        self.live["decay"] = decay.plot(decay_f, nan_d, color="C0", linewidth=1.44)[0]
        forces_box = self.legends["forces"].get_window_extent()
        self.legends["decay"] = fig.legend(*zip(*entries["decay"]), ncol=3, **_BOX, loc="lower left",
                                           bbox_to_anchor=fig.transFigure.inverted().transform(
                                               (forces_box.x0, forces_box.y0)))
        for fastener, line in self._decay_refs.items():
            self.references[2, fastener, "decay"] = line
        self.axes = (left, right, decay)
        self.view = "forces"
        self._set_live_visible(False)
        self.show_view("forces")

    # ------------------------------------------------------------------ layers
    def _set_live_visible(self, visible: bool) -> None:
        for name, artist in self.live.items():
            if name == "markers":
                for marker in artist.values():
                    marker.set_visible(visible)
            elif name == "decay":
                artist.set_visible(visible and self.view == "decay")
            elif LIVE_STYLE[name][0] == 1:
                artist.set_visible(visible and self.view == "forces")
            else:
                artist.set_visible(visible)
        if visible and self.view == "decay":
            self.live["markers"]["wheel_rail"].set_visible(False)

    def show_view(self, view: str) -> None:
        """The right panel: ``"forces"`` (Fig. 5) or ``"decay"`` (the decay rate)."""
        self.view = view
        self.axes[1].set_visible(view == "forces")
        self.axes[2].set_visible(view == "decay")
        for name, legend in self.legends.items():
            legend.set_visible(name == view)

    def geometry(self) -> dict:
        """Where the browser draws: the figure's size and each panel's box and log limits.

        Returns
        -------
        dict
            ``"width"``, ``"height"`` (CSS px at 100 dpi) and ``"panels"``: per axes
            (left, right, decay) its box ``"left"``, ``"top"``, ``"right"``, ``"bottom"`` (px
            from the figure's top left) and ``"xlim"``, ``"ylim"`` (data units, log axes).
        """
        from matplotlib.colors import to_hex

        fig = self.figure
        height = fig.bbox.height
        panels = []
        for ax in self.axes:
            box = ax.get_window_extent()
            panels.append({"left": box.x0, "top": height - box.y1, "right": box.x1,
                           "bottom": height - box.y0, "xlim": list(ax.get_xlim()),
                           "ylim": list(ax.get_ylim())})
        styles = {name: {"panel": p, "colour": to_hex(c), "width": w, "dash": list(d)}
                  for name, (p, c, w, d) in LIVE_STYLE.items()}
        return {"width": fig.bbox.width, "height": height, "panels": panels, "styles": styles}

    def background_png(self) -> bytes:
        """The static layer as a PNG, at :data:`BACKGROUND_SCALE` pixels per CSS pixel."""
        return self._png(dpi=self.figure.dpi * BACKGROUND_SCALE)

    def snapshot_png(self, dpi=None) -> bytes:
        """The whole figure, live curves included, as a PNG (for readers without a kernel)."""
        self._set_live_visible(True)
        try:
            return self._png(dpi=dpi or self.figure.dpi)
        finally:
            self._set_live_visible(False)

    def _png(self, dpi) -> bytes:
        with io.BytesIO() as buf:
            self.figure.savefig(buf, format="png", dpi=dpi)
            return buf.getvalue()


_LAYER_VERSION = 1


def _cache_root():
    """The cache folder of :func:`cached_layer` (as the derivation chain's), or None if off."""
    import os
    from pathlib import Path

    root = os.environ.get("RAILVIB_CACHE_DIR")
    if root is None:
        return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "railvib"
    return Path(root) if root.strip() else None


def cached_layer(inputs: tuple, draw) -> tuple:
    """The static layer (geometry, PNG) for ``inputs``: read from this machine's cache or drawn.

    Drawing it takes matplotlib about a second; reading it, a millisecond, so the second and
    later explorers on a machine start without matplotlib. The file's name is a hash of
    ``inputs`` (grids, rail, wheel, support, switches), of every module of the package (a
    changed model or figure draws afresh) and of matplotlib's and Python's versions.

    Parameters
    ----------
    inputs : tuple
        What the layer depends on, as bytes, numbers and strings.
    draw : callable
        No arguments; returns (geometry dict, PNG bytes).

    Returns
    -------
    tuple
        (geometry, PNG bytes).
    """
    import hashlib
    import json
    import os
    import sys
    from importlib.metadata import version
    from pathlib import Path

    root = _cache_root()
    if root is None:
        return draw()
    package = Path(__file__).resolve().parent.parent
    digest = hashlib.sha256()
    for path in sorted([*package.glob("*.py"), *package.glob("explorer/*.py")]):
        digest.update(path.read_bytes())
    digest.update(repr((inputs, version("matplotlib"), sys.version_info[:3], _LAYER_VERSION,
                        BACKGROUND_SCALE)).encode())
    path = root / f"explorer-layer-{digest.hexdigest()[:20]}"
    try:
        geometry = json.loads(path.with_suffix(".json").read_text())
        return geometry, path.with_suffix(".png").read_bytes()
    except (OSError, ValueError):
        pass
    geometry, png = draw()
    try:  # written aside, then renamed: a reader never sees half a file
        root.mkdir(parents=True, exist_ok=True)
        for suffix, data in ((".png", png), (".json", json.dumps(geometry).encode())):
            tmp = path.with_suffix(f"{suffix}.{os.getpid()}.tmp")
            tmp.write_bytes(data)
            os.replace(tmp, path.with_suffix(suffix))
    except OSError:
        pass  # a read-only home: the layer is drawn each time, nothing else changes
    return geometry, png
