"""The explorer itself: controls, readout and live curves, wired to the model."""

from __future__ import annotations

import base64
import dataclasses
import math

import numpy as np

from .._validation import as_frequencies, check_non_negative, show
from ..decay import track_decay_rate
from ..modes import (DECAY_RAIL_LOSS_FACTOR, DEFAULT_FREQUENCIES, NOISE_BANDS, curves, frozen,
                     rail_noise_level, track_peaks, with_rail_damping)
from ..parameters import CHN60, FASTENERS, SUPPORTS, Layer, Track, paper_track
from ..wheel import PAPER_WHEEL
from .controls import make_controls
from .figure import cached_layer
from .readout import readout_html

__all__ = ["Explorer", "DECAY_FREQUENCIES"]

#: The decay view's frequencies: 300 points, 100-5,000 Hz (log), where rolling noise is radiated.
DECAY_FREQUENCIES = frozen(np.geomspace(100.0, 5000.0, 300))
_LIVE = ("pad", "infrastructure", "wheel_rail", "transmitted")
#: the peaks' dots and their colours (matplotlib's C0 and C3)
_MARKERS = {"pad": "#1f77b4", "infrastructure": "#d62728", "wheel_rail": "#1f77b4"}
_ESTIMATES = ("pad_estimate", "two_mass_estimate", "mass_spring_estimate")


def _explorer_grid(frequencies) -> np.ndarray:
    """The explorer's frequency grid, checked: 1-D, at least 3 points, finite, > 0 and increasing."""
    f = as_frequencies(frequencies, name="frequencies")
    if f.ndim != 1 or f.size < 3:
        raise ValueError("frequencies must be a 1-D grid of at least 3 frequencies in Hz (to find "
                         f"peaks on it); got {show(frequencies)}.")
    if f[0] <= 0 or np.any(np.diff(f) <= 0):
        raise ValueError("frequencies must be greater than 0 Hz (the axes are logarithmic) and "
                         f"increasing; got {show(frequencies)}.")
    return f.copy()


class Explorer:
    """Interactive explorer of the pad stiffness (Figs. 2 and 5 of the paper).

    Parameters
    ----------
    frequencies : array_like, optional
        Frequency grid in Hz; default 2,000 points from 1 to 600 Hz.
    wheel : Wheel, optional
        The wheel of the right panel (Eq. 17, Fig. 5); default :data:`railvib_lib.PAPER_WHEEL`.
    rail : Rail, optional
        The rail; default :data:`railvib_lib.CHN60` (with the assumed E = 2.1e11 Pa and
        rho = 7850 kg/m^3).
    decay_rail_loss_factor : float, optional
        The rail's own loss factor in the decay view and the rail-noise figure (default 0.02;
        the paper's rail has none).

    Attributes
    ----------
    widget : ipywidgets.VBox
        The whole explorer. Display the explorer itself (``explorer`` as a cell's last line):
        its output then also holds a PNG of the figure, which a notebook that is not trusted
        shows instead of "VBox(children=...)".
    controls : dict of str to ipywidgets.Widget
        As :func:`railvib_lib.explorer.controls.make_controls`.
    readout : ipywidgets.HTML
        The peak frequencies, the lecturer's estimates and the rail-noise figure.
    view : LiveCurves
        The live curves, drawn in the browser from the arrays the kernel sends.
    figure : matplotlib.figure.Figure
        The static layer (and, for :meth:`snapshot`, the same curves drawn by matplotlib).
    lines : dict of str to matplotlib.lines.Line2D
        The four live curves in ``figure`` (``"pad"``, ``"infrastructure"``, ``"wheel_rail"``,
        ``"transmitted"``), kept up to date.

    Notes
    -----
    The rail is CHN60 with the assumed E = 2.1e11 Pa and rho = 7850 kg/m^3. The figure marks
    two estimates of the pad peak: sqrt(k_p/m_r)/2pi (the rail bouncing on the pad over a
    sleeper held still; dotted) and the upper natural frequency of the two-mass system
    (dash-dotted; :func:`railvib_lib.modes.two_mass_natural_frequencies`). The second is the
    peak (undamped): in that mode the sleeper moves against the rail, which is why the first is
    low. The rail's bending is not the reason: E_r I_r drops out of the total forces.
    """

    def __init__(self, frequencies=None, wheel=PAPER_WHEEL, rail=CHN60,
                 decay_rail_loss_factor=DECAY_RAIL_LOSS_FACTOR):
        import ipywidgets as w

        from .live_curves import LiveCurves

        self.decay_rail_loss_factor = check_non_negative("decay_rail_loss_factor",
                                                         decay_rail_loss_factor)
        self.f = DEFAULT_FREQUENCIES.copy() if frequencies is None else _explorer_grid(frequencies)
        self.wheel, self.rail = wheel, rail
        self._updating, self._noise_reference, self._references = False, {}, {}
        self._figure, self._layers, self._layer_key, self._state = None, {}, None, None
        self.controls = make_controls()
        self.readout = w.HTML()
        self.view = LiveCurves()
        self.view.set_grids(self.f, DECAY_FREQUENCIES)
        self.view.link_controls(self.controls, self.readout)
        for name, control in self.controls.items():
            handler = {"support": self._on_support}.get(name, self._on_change)
            control.observe(handler, names="value")
        self._update()
        c = self.controls
        # two columns of controls (840 px), the readout on its own row (it never wraps: a
        # JupyterLab notebook at 1,280 px with the file browser open is about 900 px wide)
        self.widget = w.VBox([
            w.HBox([w.VBox([c["pad_stiffness"], c["mass"], c["bearing_stiffness"]]),
                    w.VBox([c["support"], c["loss_factor"], c["show_references"], c["view"]])]),
            self.readout, self.view])

    @property
    def figure(self):
        """The explorer's matplotlib figure (built on first use: the browser does not need it).

        Its static layer is what the browser shows under the live curves; :meth:`snapshot` draws
        the live curves into it too.
        """
        return self._matplotlib().figure

    @property
    def lines(self) -> dict:
        """The four live curves in :attr:`figure` (``"pad"``, ``"infrastructure"``,
        ``"wheel_rail"``, ``"transmitted"``), matplotlib Line2D, kept up to date."""
        live = self._matplotlib().live
        return {name: live[name] for name in _LIVE}

    def _repr_mimebundle_(self, include=None, exclude=None):
        """The widget, with a plain PNG of its figure and a line of text beside it.

        A notebook that is not trusted (a fresh clone opened in JupyterLab) shows the PNG; a
        live kernel, or a saved widget state, shows the widget.
        """
        bundle = dict(self.widget._repr_mimebundle_(include=include, exclude=exclude))
        bundle["image/png"] = base64.b64encode(self.snapshot()).decode("ascii")
        bundle["text/plain"] = "The pad-stiffness explorer (run the notebook to move its sliders)"
        return bundle

    def snapshot(self, dpi=None) -> bytes:
        """A PNG of the explorer's figure as it is now, drawn by matplotlib (no browser).

        Cached on this machine like the static layer (:func:`~railvib_lib.explorer.figure.cached_layer`),
        keyed by the controls' values: a notebook opened at the defaults shows it without
        matplotlib.
        """
        values = tuple((name, control.value) for name, control in self.controls.items())
        inputs = (*self._layer_inputs(), values, dpi, "snapshot")
        return cached_layer(inputs, lambda: ({}, self._matplotlib().snapshot_png(dpi)))[1]

    # ------------------------------------------------------------------ model
    def track(self) -> Track:
        """The track the controls describe."""
        c = self.controls
        eta = c["loss_factor"].value
        return Track(self.rail, Layer(c["pad_stiffness"].value * 1e6, eta), c["mass"].value,
                     Layer(c["bearing_stiffness"].value * 1e6, eta), name="explorer")

    def peak_frequencies(self) -> dict:
        """The current peaks and estimates, Hz (:func:`railvib_lib.modes.track_peaks`).

        With the paper's loss factor 0.25 the damped peak ``"pad"`` lies above
        ``"two_mass_estimate"`` by the damping's shift: 0.2 % or less on the paper's four
        tracks, at most 2.0 % over the slider's pads (5-500 MN/m^2, either support), the most
        at 5 MN/m^2 on the booted sleeper, where the two modes come close.
        """
        return dict(self._peaks)

    def decay_numbers(self) -> dict:
        """The decay view's numbers for the current track (rail loss factor ``decay_rail_loss_factor``).

        Returns
        -------
        dict
            ``"tdr_500"``: the EN 15461 track decay rate at 500 Hz, dB/m; ``"noise_change"``:
            the change of the rail's sound power over the 250-2,000 Hz bands for the ISO 3095
            roughness at 80 km/h, against the paper's rail pad on the same support, dB,
            positive = louder (:func:`railvib_lib.modes.rail_noise_level`, as notebook 08);
            ``"rail_loss_factor"``: the rail's loss factor they assume.
        """
        return dict(self._decay)

    # ------------------------------------------------------------------ updates
    def close(self) -> None:
        """Close the explorer's widgets (their browser views go) and free its figure."""
        for widget in _all_widgets(self.widget):  # containers, controls, readout, view, styles
            widget.close()
        if self._figure is not None:
            self._figure.figure.clear()
            self._figure = None

    def _on_support(self, change):
        if change["new"] not in SUPPORTS:  # set from code to something that is not a preset
            self._updating = True
            try:
                change["owner"].value = change["old"]
            finally:
                self._updating = False
            self.readout.value += (f"<p style='color: #b00'>support = {show(change['new'])} refused: "
                                   f"the supports are {', '.join(SUPPORTS)}.</p>")
            return
        preset = SUPPORTS[change["new"]]
        self._updating = True
        try:
            self.controls["mass"].value = preset["mass"]
            self.controls["bearing_stiffness"].value = preset["bearing"] / 1e6
        finally:
            self._updating = False
        self._on_change(None)

    def _on_change(self, change):
        if self._updating:
            return
        try:
            self._update()
        except ValueError as exc:  # a value typed or set outside the model's range
            if change is None:
                raise
            control = change["owner"]
            self._updating = True
            try:
                control.value = change["old"]  # refuse it, keep the last good value
            finally:
                self._updating = False
            self._update()
            self.readout.value += (f"<p style='color: #b00'>{control.description} = "
                                   f"{show(change['new'])} refused: {exc}</p>")

    def _update(self):
        c, peaks, decay, series, markers, vlines = self._frame(self.track())
        self._peaks, self._state = peaks, (c, peaks, decay)
        self._show_layer()
        if self._figure is not None:
            self._sync_figure()
        self.view.show(series, markers, vlines)  # first: the browser draws while the kernel goes on
        self._decay = self._decay_numbers(self.track())
        self.readout.value = readout_html(peaks, self._decay)
        self._send_ahead()

    def _frame(self, track):
        """The curves, dots and estimate lines of one track, as the browser draws them."""
        c = curves(track, self.f, self.wheel)
        peaks = track_peaks(track, self.f, self.wheel, curves_=c)
        forces = self.controls["view"].value == "forces"
        decay = None if forces else track_decay_rate(
            with_rail_damping(track, self.decay_rail_loss_factor), DECAY_FREQUENCIES)
        markers = [(n, peaks[n], np.interp(peaks[n], self.f, c[n]), _MARKERS[n])
                   for n in _MARKERS if forces or n != "wheel_rail"]
        series = [*((n, "forces", c[n] if forces or n in ("pad", "infrastructure") else None)
                    for n in _LIVE), ("decay", "decay", decay)]
        return c, peaks, decay, series, markers, [(n, peaks[n]) for n in _ESTIMATES]

    def _decay_numbers(self, track) -> dict:
        support = self.controls["support"].value
        if support not in self._noise_reference:
            ref = with_rail_damping(paper_track(support, "rail_pad", rail=self.rail),
                                    self.decay_rail_loss_factor)
            self._noise_reference[support] = rail_noise_level(ref, self.wheel)
        damped = with_rail_damping(track, self.decay_rail_loss_factor)
        return {"tdr_500": float(track_decay_rate(damped, 500.0)),
                "noise_change": rail_noise_level(damped, self.wheel) - self._noise_reference[support],
                "rail_loss_factor": self.decay_rail_loss_factor}

    def _send_ahead(self):
        """The frames of the pad slider's next values (one arrow key, Page Up/Down), sent ahead,
        so that the browser draws a key press at once (:meth:`LiveCurves.show_ahead`)."""
        slider = self.controls["pad_stiffness"]
        exponent, entries = math.log10(slider.value), []
        for steps in (-1, 1, -5, 5):
            e = exponent + steps * slider.step
            if not slider.min - 1e-9 <= e <= slider.max + 1e-9:
                continue
            value = 10 ** e
            track = dataclasses.replace(self.track(), pad=Layer(value * 1e6, self.track().pad.loss_factor))
            try:
                _c, peaks, _d, series, markers, vlines = self._frame(track)
                html = readout_html(peaks, self._decay_numbers(track))
            except ValueError:
                continue
            entries.append((value, series, markers, vlines, html))
        self.view.show_ahead(entries)

    # ------------------------------------------------------------------ the static layer
    def _key(self) -> tuple:
        c = self.controls
        return c["support"].value, c["show_references"].value, c["view"].value

    def _show_layer(self):
        """The static layer of this support, reference switch and view: from memory, from the
        disk cache (:func:`railvib_lib.explorer.figure.cached_layer`), or drawn."""
        key = self._key()
        if key == self._layer_key:
            return
        if key not in self._layers:
            self._layers[key] = cached_layer((*self._layer_inputs(), key),
                                             lambda: self._draw_layer(key))
        geometry, png = self._layers[key]
        with self.view.hold_sync():
            if self.view.geometry != geometry:
                self.view.geometry = geometry
            self.view.background = png
        self._layer_key = key

    def _layer_inputs(self) -> tuple:
        return (self.f.tobytes(), DECAY_FREQUENCIES.tobytes(), self.decay_rail_loss_factor,
                repr(self.rail), repr(self.wheel))

    def _draw_layer(self, key) -> tuple:
        figure = self._matplotlib()
        self._apply_key(key)
        return figure.geometry(), figure.background_png()

    def _matplotlib(self):
        """The matplotlib figure, built on first use and brought up to date."""
        if self._figure is None:
            from .figure import ExplorerFigure

            self._figure = ExplorerFigure(self.f, DECAY_FREQUENCIES, NOISE_BANDS,
                                          self.decay_rail_loss_factor)
            self._sync_figure()
        return self._figure

    def _apply_key(self, key):
        support, show_references, view = key
        self._figure.show_view(view)
        for fastener in FASTENERS:
            if show_references and (support, fastener) not in self._references:
                paper = paper_track(support, fastener, rail=self.rail)
                refs = curves(paper, self.f, self.wheel)
                refs["decay"] = track_decay_rate(
                    with_rail_damping(paper, self.decay_rail_loss_factor), DECAY_FREQUENCIES)
                self._references[support, fastener] = refs
            for (_panel, fa, q), line in self._figure.references.items():
                if fa == fastener:
                    line.set_visible(show_references)
                    if show_references:
                        line.set_ydata(self._references[support, fastener][q])

    def _sync_figure(self):
        """The current state in the matplotlib figure (drawn only by :meth:`snapshot`)."""
        self._apply_key(self._key())
        c, peaks, decay = self._state
        live = self._figure.live
        for name in _LIVE:
            live[name].set_ydata(c[name])
        if decay is not None:
            live["decay"].set_ydata(decay)
        for name, marker in live["markers"].items():
            marker.set_data([peaks[name]], [np.interp(peaks[name], self.f, c[name])])
        for name in _ESTIMATES:
            live[name].set_xdata([peaks[name], peaks[name]])


def _all_widgets(widget) -> list:
    """A widget, its children, and their layouts and styles (widgets too), depth first."""
    found = [widget]
    for name in ("layout", "style"):
        part = getattr(widget, name, None)
        if part is not None and hasattr(part, "close"):
            found.append(part)
    for child in getattr(widget, "children", ()):
        found += _all_widgets(child)
    return found
