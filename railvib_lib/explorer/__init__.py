"""The pad-stiffness explorer: ipywidgets controls over Figs. 2 and 5, drawn in the browser.

A lecturer drags the pad stiffness from a stiff rail pad (100 MN/m^2) to a super-elastic
fastener (20 MN/m^2) and the pad peak slides from about 225 Hz to about 102 Hz; the force into
the structure and the wheel/rail force under a 1 um roughness change with it.

The pieces, each named for what it does:

- :mod:`.controls`: the sliders and presets, on grids that hold the paper's values;
- :mod:`.live_curves`: the live curves, drawn in the browser from the arrays the kernel sends
  (an anywidget canvas);
- :mod:`.figure`: the static layer under them (matplotlib: axes, legends, the paper's curves);
- :mod:`.readout`: the peaks and estimates as HTML;
- :mod:`.static`: a plain figure for several pads at once, for readers without a kernel;
- :mod:`.app`: :class:`Explorer`, which wires them to the model.

The model's results it shows (the two-mass modes, a track's peaks, the rail-noise figure) are
in :mod:`railvib_lib.modes`; they are importable from here too, as before.
"""

from ..modes import (DECAY_RAIL_LOSS_FACTOR, DEFAULT_FREQUENCIES, NOISE_BANDS, curves,
                     peak_frequency, rail_noise_level, rail_noise_power, track_peaks,
                     two_mass_modes, two_mass_natural_frequencies, upper_mode_peak,
                     with_rail_damping)
from .app import DECAY_FREQUENCIES, Explorer
from .controls import BEARING_GRID, MASS_GRID, PAD_GRID, PAD_STEP, log_slider_grid
from .figure import FIGURE_SIZE


def __getattr__(name):
    # the plain figure needs matplotlib, which the live explorer does not: imported on first use
    if name in ("static_figure", "as_image"):
        from . import static

        return getattr(static, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

__all__ = ["Explorer", "peak_frequency", "upper_mode_peak", "two_mass_natural_frequencies",
           "two_mass_modes", "curves", "track_peaks", "static_figure", "as_image",
           "DEFAULT_FREQUENCIES", "log_slider_grid", "PAD_GRID", "PAD_STEP", "MASS_GRID",
           "BEARING_GRID", "DECAY_FREQUENCIES", "DECAY_RAIL_LOSS_FACTOR", "NOISE_BANDS",
           "with_rail_damping", "rail_noise_power", "rail_noise_level", "FIGURE_SIZE"]
