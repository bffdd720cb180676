"""The explorer's controls: log sliders on grids that hold the paper's values, and the presets."""

from __future__ import annotations

import math

from ..parameters import FASTENERS, PAPER_LOSS_FACTOR, SUPPORTS

__all__ = ["log_slider_grid", "PAD_GRID", "PAD_STEP", "MASS_GRID", "BEARING_GRID", "make_controls"]


def log_slider_grid(anchor: float, other: float, steps_between: int, low: float, high: float) -> tuple:
    """A log10 slider grid on which two values sit exactly: (min, max, step) of the exponent.

    The slider snaps to its grid, and snapping writes the value back, so the presets must be on
    it: ``anchor`` and ``other`` are ``steps_between`` steps apart, and the ends are the grid
    points nearest ``low`` and ``high``.
    """
    step = abs(math.log10(other / anchor)) / steps_between
    a = math.log10(anchor)
    return (a - round(math.log10(anchor / low) / step) * step,
            a + round(math.log10(high / anchor) / step) * step, step)


#: The pad slider (MN/m^2): the paper's 20 and 100 are 80 steps apart, so one arrow key press
#: multiplies k_p by 5**(1/80) = 1.0203 (2.0 %), Page Up/Down (five steps) by 1.106; 4.99-500.
PAD_GRID = log_slider_grid(100.0, 20.0, 80, 5.0, 500.0)
PAD_STEP = PAD_GRID[2]
#: The mass slider (kg/m): booted sleeper 300 and slab 1,000, 61 steps of 2.0 % apart; 49.8-5,045.
MASS_GRID = log_slider_grid(300.0, 1000.0, 61, 50.0, 5000.0)
#: The bearing slider (MN/m^2): booted sleeper 25 and slab 15, 26 steps of 2.0 % apart; 1.02-495.
BEARING_GRID = log_slider_grid(25.0, 15.0, 26, 1.02, 500.0)


def make_controls() -> dict:
    """The explorer's widgets, at the paper's booted sleeper with its rail pad.

    Returns
    -------
    dict of str to ipywidgets.Widget
        ``"pad_stiffness"`` (log slider, MN/m^2), ``"support"`` (booted sleeper / floating slab
        preset), ``"mass"`` (rho_l, kg/m), ``"bearing_stiffness"`` (MN/m^2), ``"loss_factor"``
        (eta of both layers), ``"show_references"`` (the paper's two fasteners in grey) and
        ``"view"`` (the right panel: forces or decay rate).
    """
    import ipywidgets as w

    preset = SUPPORTS["booted_sleeper"]
    style = {"description_width": "140px"}
    layout = w.Layout(width="420px")

    def log_slider(value, grid, fmt, description, **kw):
        return w.FloatLogSlider(value=value, base=10, min=grid[0], max=grid[1], step=grid[2],
                                readout_format=fmt, description=description, style=style,
                                layout=layout, **kw)

    return {
        "pad_stiffness": log_slider(FASTENERS["rail_pad"]["pad"] / 1e6, PAD_GRID, ".1f",
                                    "pad k_p (MN/m²)", continuous_update=True),
        "support": w.ToggleButtons(options=[(SUPPORTS[s]["label"], s) for s in SUPPORTS],
                                   value="booted_sleeper", description="support",
                                   style={"description_width": "60px", "button_width": "130px"}),
        "mass": log_slider(preset["mass"], MASS_GRID, ".0f", "mass ρ_l (kg/m)"),
        "bearing_stiffness": log_slider(preset["bearing"] / 1e6, BEARING_GRID, ".1f",
                                        "bearing k_b (MN/m²)"),
        "loss_factor": w.FloatSlider(value=PAPER_LOSS_FACTOR, min=0.02, max=0.6, step=0.01,
                                     readout_format=".2f", description="loss factor η", style=style,
                                     layout=layout),
        "show_references": w.Checkbox(value=True, description="the paper's two fasteners (grey)",
                                      indent=False),
        "view": w.ToggleButtons(options=[("forces (Fig. 5)", "forces"),
                                         ("decay rate", "decay")],
                                value="forces", description="right panel",
                                style={"description_width": "80px", "button_width": "125px"}),
    }
