"""The explorer's readout: the peaks, the lecturer's estimates and the rail-noise figure, as HTML."""

from __future__ import annotations

import numpy as np

__all__ = ["readout_html"]


def _signed(x: float, digits: int = 1) -> str:
    return f"{round(x, digits) + 0.0:+.{digits}f}"  # + 0.0: no "-0.0"


def readout_html(p: dict, d: dict | None = None) -> str:
    """The readout's table.

    Parameters
    ----------
    p : dict
        :func:`railvib_lib.modes.track_peaks` of the track, Hz.
    d : dict, optional
        ``"noise_change"`` (dB), ``"tdr_500"`` (dB/m) and ``"rail_loss_factor"`` (-), as
        :meth:`Explorer.decay_numbers`.

    Returns
    -------
    str
        An HTML table, always with the same rows (so the figure below never jumps); its last
        row is blank unless the highest pad-force value is the lower mode.
    """
    def off(est, real, first=False):
        return f"({_signed(100 * (est / real - 1))} %{' off the peak' if first else ''})"

    if np.isfinite(p["pad"]):
        pad = f"<b>{p['pad']:.1f} Hz</b>"
        two_mass = off(p["two_mass_estimate"], p["pad"], first=True)
        held = off(p["pad_estimate"], p["pad"])
    else:
        pad, two_mass, held = "<b>none</b>", "(no pad-force peak at the upper mode)", ""
    highest = "&nbsp;"
    if not np.isfinite(p["pad"]) or abs(p["pad_highest"] / p["pad"] - 1) > 0.01:
        highest = (f"highest |F_pad/F| at {p['pad_highest']:.1f} Hz, "
                   f"the lower mode (two-mass (lower) = {p['two_mass_lower']:.1f} Hz)")
    wheel = (f"<b>{p['wheel_rail']:.1f} Hz</b>" if np.isfinite(p["wheel_rail"])
             else "<b>none above 30 Hz</b>")
    rows = [
        ("pad-force peak", "pad-peak", pad,
         f"two-mass (upper) = {p['two_mass_estimate']:.1f} Hz {two_mass}"),
        ("", None, "", f"sleeper held still √(k_p/m_r)/2π = {p['pad_estimate']:.1f} Hz {held}"),
        ("T_F peak", "infrastructure-peak", f"<b>{p['infrastructure']:.1f} Hz</b>",
         f"two-mass (lower) = {p['two_mass_lower']:.1f} Hz "
         f"{off(p['two_mass_lower'], p['infrastructure'], first=True)}"),
        ("", None, "", f"sleeper alone √(k_b/ρ_l)/2π = {p['mass_spring_estimate']:.1f} Hz "
         f"{off(p['mass_spring_estimate'], p['infrastructure'])}"),
        ("wheel/rail peak", "wheel-rail-peak", wheel, "the coupled wheel–track resonance"),
    ]
    if d is not None:
        rows += [("rail noise change", "rail-noise", f"<b>{_signed(d['noise_change'])} dB</b>",
                  "vs the paper's rail pad, same support, 250–2,000 Hz (+: louder)"),
                 ("", None, "", "ISO 3095 limit roughness at 80 km/h; rail η_r = "
                  f"{d.get('rail_loss_factor', 0.02):g}"),
                 ("track decay", "decay-500", f"<b>{d['tdr_500']:.2f} dB/m</b>", "at 500 Hz (EN 15461)")]
    rows.append(("", None, "", highest))
    cells = "".join(
        f"<tr><td>{name}</td><td{f' id={chr(39)}{key}{chr(39)}' if key else ''}>{value}</td>"
        f"<td>{note}</td></tr>" for name, key, value, note in rows)
    return ("<table style='font-family: monospace; font-size: 13px; white-space: nowrap'>"
            f"{cells}</table>")
