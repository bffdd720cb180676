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
    """

    _esm = Path(__file__).with_name("live_curves.js")
    background = traitlets.Bytes(b"").tag(sync=True)
    geometry = traitlets.Dict().tag(sync=True)
    grid_forces = traitlets.Bytes(b"").tag(sync=True)
    grid_decay = traitlets.Bytes(b"").tag(sync=True)
    ydata = traitlets.Bytes(b"").tag(sync=True)
    frame = traitlets.Dict().tag(sync=True)

    def set_grids(self, forces, decay) -> None:
        self.grid_forces = np.asarray(forces, dtype=np.float32).tobytes()
        self.grid_decay = np.asarray(decay, dtype=np.float32).tobytes()

    def show(self, series, markers, vlines) -> None:
        """Send one frame: ``series`` a list of (name, grid name, values or None when hidden),
        ``markers`` of (name, x, y, colour), ``vlines`` of (name, x); one message."""
        sizes = {"forces": len(self.grid_forces) // 4, "decay": len(self.grid_decay) // 4}
        parts, described = [], []
        for name, grid, values in series:
            n = sizes[grid]
            parts.append(np.full(n, np.nan, np.float32) if values is None
                         else np.asarray(values, dtype=np.float32).reshape(n))
            described.append({"name": name, "grid": f"grid_{grid}", "visible": values is not None})
        frame = {"series": described, "count": self.frame.get("count", 0) + 1,
                 "markers": [{"name": n, "x": _finite(x), "y": _finite(y), "colour": c}
                             for n, x, y, c in markers],
                 "vlines": [{"name": n, "x": _finite(x)} for n, x in vlines]}
        with self.hold_sync():
            self.ydata = np.concatenate(parts).tobytes()
            self.frame = frame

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
