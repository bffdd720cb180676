"""Exercises of notebook 07 (insertion loss in one-third-octave bands, ISO 3095 roughness): the checks.

This module ships with the student edition: it holds no answer. A numeric reference is computed
from the library (:mod:`railvib_lib.bands`, :mod:`railvib_lib.wheel`) when a check runs, inside
the lambda given to :func:`register`; no helper here computes an asked quantity, whatever its
arguments (they build a band's edges, a force curve, a mistake, a deflection for the design).
The model solutions are in :mod:`railvib_lib.exercises.answer_key.nb07` (the lecturer's copy only).
"""

import numpy as np

import railvib_lib as rv

from ._core import register


# ---------------------------------------------------------------- 07.1: f = v / lambda
def _edges(centre):
    """The exact [lower, upper] edge frequencies (Hz) of the one-third-octave band ``centre``."""
    _, lower, upper = rv.third_octave_bands(centre, centre)
    return float(lower[0]), float(upper[0])


register("07.1", "warm-up", "numeric", "the roughness wavelengths that excite the 40 Hz band at 120 km/h",
         reference=lambda: [(120.0 / 3.6) / _edges(40.0)[1], (120.0 / 3.6) / _edges(40.0)[0]],
         mistakes=((lambda ref: 3.6 * np.asarray(ref), "the speed is still in km/h: lambda = v/f needs "
                    "v in m/s"),
                   (lambda: [(120.0 / 3.6) / _edges(31.5)[1], (120.0 / 3.6) / _edges(31.5)[0]],
                    "these are the wavelengths of the 31.5 Hz band: use the 40 Hz band's own edges"),
                   (lambda: [(120.0 / 3.6) / _edges(50.0)[1], (120.0 / 3.6) / _edges(50.0)[0]],
                    "these are the wavelengths of the 50 Hz band: use the 40 Hz band's own edges"),
                   (lambda: [(120.0 / 3.6) / 40.0] * 2, "both numbers are the centre frequency's "
                    "wavelength: the band runs from its lower to its upper edge")),
         unit="m", rtol=1e-2,
         hint="work in m/s, and take the band's two edge frequencies, not its centre; the higher "
              "edge frequency belongs to the shorter wavelength",
         written=True)


# ---------------------------------------------------------------- 07.2: interpolate the ISO 3095 table
def _linear_in_wavelength(speed_kmh, centre):
    """The same level interpolated linearly in lambda, not in log10(lambda)."""
    lam, level = rv.ISO3095_ROUGHNESS_LIMIT
    order = np.argsort(lam)
    return float(np.interp((speed_kmh / 3.6) / centre, lam[order], level[order]))


register("07.2", "core", "numeric", "ISO 3095 limit level in the 250 Hz band at 100 km/h",
         reference=lambda: float(rv.roughness_band_levels(rv.third_octave_bands(250, 250),
                                                           100.0 / 3.6)[0]),
         mistakes=((lambda: _linear_in_wavelength(100.0, 250.0),
                    "this is interpolated linearly in lambda: the table is read linearly in log10(lambda)"),
                   (lambda: 4.9, "this is the 10 cm entry itself: interpolate between the two entries "
                    "around lambda"),
                   (lambda: 7.0, "this is the 12.5 cm entry itself: interpolate between the two entries "
                    "around lambda"),
                   (lambda: float(rv.roughness_band_levels(rv.third_octave_bands(250, 250),
                                                           100.0)[0]),
                    "the speed was multiplied by 3.6: divide km/h by 3.6 for m/s")),
         unit="dB re 1 um", rtol=5e-4, atol=0.03,      # a level: judged to 0.03 dB
         hint="find the wavelength the band's nominal centre sees at this speed, the two table entries "
              "on either side of it, and interpolate on a logarithmic wavelength axis",
         written=True)


# ---------------------------------------------------------------- 07.3: a band force level by quadrature
def _centre_only(support, fastener, centre, speed_kmh):
    """The mistake: |F_b/R|^2 at the centre frequency only."""
    track = rv.paper_track(support, fastener)
    rough = rv.roughness_band_levels(rv.third_octave_bands(centre, centre), speed_kmh / 3.6)[0]
    h = abs(complex(rv.transfer_function(track, rv.PAPER_WHEEL, np.array([float(centre)]))[0]))
    return float(rough + 20 * np.log10(h * 1e-6))


def _mean_of_modulus(support, fastener, centre, speed_kmh):
    """The mistake: the band mean of |F_b/R|, squared, instead of the band mean of |F_b/R|^2."""
    track = rv.paper_track(support, fastener)
    bands = rv.third_octave_bands(centre, centre)
    rough = rv.roughness_band_levels(bands, speed_kmh / 3.6)[0]
    f = np.linspace(bands[1][0], bands[2][0], 4001)
    h = np.abs(rv.transfer_function(track, rv.PAPER_WHEEL, f))
    return float(rough + 20 * np.log10(np.trapezoid(h, f) / (f[-1] - f[0]) * 1e-6))


_SLAB_SE_80 = ("floating_slab", "super_elastic", 80.0, 80.0)

register("07.3", "core", "numeric",
         "band force level into the structure, floating slab + super-elastic, 80 Hz band, 80 km/h",
         reference=lambda: float(rv.band_force_levels(rv.paper_track("floating_slab", "super_elastic"),
                                                      rv.PAPER_WHEEL, rv.third_octave_bands(80, 80),
                                                      80.0 / 3.6)[0]),
         mistakes=((lambda: _centre_only(*_SLAB_SE_80),
                    "this is |F_b/R|^2 at the centre frequency only: average it over the whole band"),
                   (lambda: _mean_of_modulus(*_SLAB_SE_80),
                    "this squares the band mean of |F_b/R|: energies add, so average |F_b/R|^2 itself"),
                   (lambda ref: ref + 120.0, "this is 120 dB too high: H from rv.transfer_function is in "
                    "N/m, the roughness in um, so |F_b/R|^2 needs the factor 1e-12"),
                   (lambda ref: ref - 120.0, "this is 120 dB too low: the factor 1e-12 turns (N/m)^2 into "
                    "(N/um)^2, it is applied once")),
         unit="dB re 1 N", rtol=5e-4, atol=0.04,       # a level: judged to about 0.05 dB
         hint="average the squared modulus over the band, between its exact edges on a fine grid, "
              "divide by the band's width, and mind the change of unit from metres to micrometres",
         written=True)


# ---------------------------------------------------------------- 07.4: design a fastener, deflection limit
_TARGET = 9.0           # dB in every band from 100 Hz to 1 kHz (the client's fallback from 15 dB)
_DEFLECTION_MAX = 3.5e-3  # m: notebook 05's limit, static rail deflection under the wheel load
_WHEEL_LOAD = 100e3     # N, static wheel load on one rail


def _static_deflection(kp):
    """Static rail deflection of the undamped booted-sleeper track (no loss factors) at 0 Hz, m."""
    ref = rv.paper_track("booted_sleeper", "rail_pad")
    undamped = rv.Track(ref.rail, rv.Layer(kp), ref.mass, rv.Layer(ref.bearing.stiffness))
    return float(_WHEEL_LOAD * np.real(rv.rail_receptance(undamped, 0.0)))


def _past(value, limit, above, decimals=2):
    """``value`` printed with enough decimals that it reads on its side of ``limit`` (never as it)."""
    while decimals < 9 and (round(value, decimals) > limit) != above:
        decimals += 1
    return f"{value:.{decimals}f}"


def _pad_design(answer):
    kp = float(answer)
    if not np.isfinite(kp) or kp <= 0:
        return False, "k_p must be a positive stiffness in N/m² (per metre of rail)"
    if kp < 1e4:
        return False, f"k_p = {kp:.3g} N/m² is far too soft: give it in N/m² (e.g. 50e6 for 50 MN/m²)"
    if kp > 1e10:
        return False, f"k_p = {kp:.3g} N/m² is far stiffer than any fastener; give it in N/m²"
    ref = rv.paper_track("booted_sleeper", "rail_pad")
    track = rv.Track(ref.rail, rv.Layer(kp, 0.25), ref.mass, ref.bearing)
    centres, lower, upper = rv.third_octave_bands(100, 1000)
    il = rv.insertion_loss(track, ref, rv.PAPER_WHEEL, (centres, lower, upper))
    worst = int(np.argmin(il))
    sink = _static_deflection(kp)
    problems = []
    if sink > _DEFLECTION_MAX:
        problems.append(f"the rail sinks {_past(sink * 1e3, 3.5, True, 3)} mm under the 100 kN wheel "
                        "(limit 3.5 mm)")
    if il[worst] < _TARGET:
        problems.append(f"the insertion loss is only {_past(il[worst], _TARGET, False)} dB in the "
                        f"{centres[worst]:g} Hz band (target 9 dB)")
    if problems:
        return False, f"with k_p = {kp / 1e6:.3g} MN/m² " + " and ".join(problems)
    return True, (f"with k_p = {kp / 1e6:.3g} MN/m² the insertion loss is at least {il[worst]:.2f} dB in "
                  f"every band from 100 Hz to 1 kHz (lowest in the {centres[worst]:g} Hz band) and the rail "
                  f"sinks {sink * 1e3:.2f} mm")


register("07.4", "stretch", "design",
         "a fastener for >= 9 dB insertion loss from 100 Hz to 1 kHz within notebook 05's 3.5 mm deflection",
         property=_pad_design,
         hint="a softer fastener isolates more but sinks further: scan k_p and keep the values that pass "
              "both tests",
         written=True)


# ---------------------------------------------------------------- 07.5: the bogie and the low peak
def _force_curve(wheel):
    """|F/R| (N/m) of the wheel/rail force on the booted sleeper + rail pad, 10 to 50 Hz: (f, |F/R|)."""
    f = np.linspace(10.0, 50.0, 40001)
    return f, np.abs(rv.transfer_function(rv.paper_track("booted_sleeper", "rail_pad"), wheel, f,
                                          "interaction"))


def _first_max(curve):
    """The abscissa of the first interior local maximum of a sampled curve ``(x, y)``."""
    x, y = curve
    return float(x[np.flatnonzero((y[1:-1] > y[:-2]) & (y[1:-1] > y[2:]))[0] + 1])


def _rigid(mass):
    """A wheel with no suspension: one rigid ``mass`` (kg) on the contact spring."""
    return rv.Wheel(mass)


_W = rv.PAPER_WHEEL


register("07.5", "core", "numeric",
         "low-frequency peak of the wheel/rail force with twice the bogie mass (booted sleeper, rail pad)",
         reference=lambda: _first_max(_force_curve(rv.Wheel(
             _W.mass, 2 * _W.bogie_mass, _W.suspension_stiffness, _W.suspension_damping,
             _W.contact_stiffness))),
         mistakes=((lambda: _first_max(_force_curve(_W)), "this is the peak with the paper's own "
                    "bogie: double bogie_mass"),
                   (lambda: _first_max(_force_curve(_rigid(_W.mass + 2 * _W.bogie_mass))),
                    "this is the rigid mass of wheel plus doubled bogie (the comparison): keep the "
                    "suspension and its damper"),
                   (lambda: _first_max(_force_curve(_rigid(_W.mass))),
                    "this is the bare wheel: the bogie is missing"),
                   (lambda: _first_max(_force_curve(_rigid(_W.mass + _W.bogie_mass))),
                    "this is the paper's wheel and bogie as one rigid mass: keep the suspension, "
                    "double only the bogie")),
         unit="Hz", rtol=1e-2,
         hint="change only the bogie's mass of the paper's wheel, keep its suspension and damper, and "
              "look for the first maximum of the wheel/rail force above 10 Hz",
         written=True)
