"""The explorer's live curves: the kernel sends arrays, the browser draws the lines.

An `anywidget <https://anywidget.dev>`_ widget whose browser side (``live_curves.js``, one
canvas) draws a PNG of the static layer (:class:`railvib_lib.explorer.figure.ExplorerFigure`)
and, over it, the live curves, the peaks' dots and the estimate lines. Per change the kernel
sends the curves as one float32 buffer (a binary websocket frame, no JSON numbers) and a small
JSON description; the frequency grids and the background go once. Its state is an ordinary
widget state, so JupyterLab saves it with the notebook and reopens it drawn, kernel or not.
"""

from __future__ import annotations

from pathlib import Path

import anywidget
import numpy as np
import traitlets

__all__ = ["LiveCurves"]


class LiveCurves(anywidget.AnyWidget):
    """A canvas that draws log-log curves over a static background, in the browser.

    Traits (all synced)
    -------------------
    background : bytes
        PNG of the static layer.
    geometry : dict
        ``width``, ``height`` (CSS px), ``panels`` (pixel boxes, log limits) and ``styles``
        (per curve name: panel, colour, width, dash), as
        :meth:`~railvib_lib.explorer.figure.ExplorerFigure.geometry`.
    grid_forces, grid_decay : bytes
        The two frequency grids, float32, Hz.
    ydata : bytes
        The curves of ``frame["series"]``, one after the other, float32.
    frame : dict
        ``series`` (name, grid, visible, in the order of ``ydata``), ``markers`` (name, x, y,
        colour), ``vlines`` (name, x) and ``count`` (frames sent).
    ahead, ahead_ydata : dict, bytes
        The frames of the pad slider's next values (:meth:`show_ahead`), float16.
    controls : dict
        References to the control widgets (:meth:`link_controls`).
    """

    _esm = Path(__file__).with_name("live_curves.js")
    background = traitlets.Bytes(b"").tag(sync=True)
    geometry = traitlets.Dict().tag(sync=True)
    grid_forces = traitlets.Bytes(b"").tag(sync=True)
    grid_decay = traitlets.Bytes(b"").tag(sync=True)
    ydata = traitlets.Bytes(b"").tag(sync=True)
    frame = traitlets.Dict().tag(sync=True)
    ahead = traitlets.Dict().tag(sync=True)
    ahead_ydata = traitlets.Bytes(b"").tag(sync=True)
    controls = traitlets.Dict().tag(sync=True)

    def link_controls(self, controls: dict, readout) -> None:
        """Let the browser side watch the controls (and set the readout) directly.

        ``controls``: name to widget; the one named ``"pad_stiffness"`` is the slider whose next
        values :meth:`show_ahead` sends. The references are anywidget's ("anywidget:<model id>",
        resolved in the browser by ``host.getModel``).
        """
        refs = {name: f"anywidget:{w.model_id}" for name, w in controls.items()}
        refs["readout"] = f"anywidget:{readout.model_id}"
        self.controls = refs

    def set_grids(self, forces, decay) -> None:
        self.grid_forces = np.asarray(forces, dtype=np.float32).tobytes()
        self.grid_decay = np.asarray(decay, dtype=np.float32).tobytes()

    def _pack(self, series, markers, vlines) -> tuple:
        sizes = {"forces": len(self.grid_forces) // 4, "decay": len(self.grid_decay) // 4}
        parts, described = [], []
        for name, grid, values in series:
            n = sizes[grid]
            parts.append(np.full(n, np.nan, np.float32) if values is None
                         else np.asarray(values, dtype=np.float32).reshape(n))
            described.append({"name": name, "grid": f"grid_{grid}", "visible": values is not None})
        frame = {"series": described,
                 "markers": [{"name": n, "x": _finite(x), "y": _finite(y), "colour": c}
                             for n, x, y, c in markers],
                 "vlines": [{"name": n, "x": _finite(x)} for n, x in vlines]}
        return np.concatenate(parts), frame

    def show(self, series, markers, vlines) -> None:
        """Send one frame: ``series`` a list of (name, grid name, values or None when hidden),
        ``markers`` of (name, x, y, colour), ``vlines`` of (name, x); one message."""
        data, frame = self._pack(series, markers, vlines)
        frame["count"] = self.frame.get("count", 0) + 1
        with self.hold_sync():
            self.ydata = data.tobytes()
            self.frame = frame

    def show_ahead(self, entries) -> None:
        """Send the frames of the pad slider's next values, before any is asked for.

        ``entries``: (pad value as the slider holds it, series, markers, vlines, readout HTML).
        The browser draws one of them the moment the slider reaches its value (and shows its
        readout), without waiting for the kernel, whose own frame then follows with the same
        numbers. They belong to the last frame sent: any other control that moves in the
        browser sets them aside until the kernel has sent newer ones.
        """
        parts, described, offset = [], [], 0
        for value, series, markers, vlines, readout in entries:
            data, frame = self._pack(series, markers, vlines)
            frame.update(value=float(value), offset=offset, readout=readout)
            parts.append(data)
            described.append(frame)
            offset += data.size
        data = np.concatenate(parts) if parts else np.zeros(0, np.float32)
        # half precision (2 bytes a value): 0.05 % on a log axis, far below a pixel; values above
        # its range (65,504) are held at 60,000, far above every panel's top, so a line still
        # leaves the panel where it should; the kernel's own frame, in float32, follows anyway
        data = np.where(np.isnan(data), np.nan, np.clip(data, 0.0, 6e4)).astype(np.float16)
        with self.hold_sync():
            self.ahead_ydata = data.tobytes()
            self.ahead = {"frame": self.frame.get("count", 0), "entries": described}

    def curve(self, name: str) -> np.ndarray:
        """The values of one curve as sent to the browser (float32), or None if hidden."""
        y = np.frombuffer(self.ydata, dtype=np.float32)
        sizes = {"grid_forces": len(self.grid_forces) // 4, "grid_decay": len(self.grid_decay) // 4}
        offset = 0
        for s in self.frame["series"]:
            n = sizes[s["grid"]]
            if s["name"] == name:
                return y[offset:offset + n] if s["visible"] else None
            offset += n
        raise KeyError(name)


def _finite(x):
    """A float for JSON: NaN and infinities become None (JSON has neither)."""
    x = float(x)
    return x if np.isfinite(x) else None
