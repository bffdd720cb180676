"""Notebook 07's answer key: model solutions and answers that must fail (lecturer's copy only)."""

import numpy as np

import railvib_lib as rv

from .. import _nb07
from ._provide import provide


def _wavelengths_by_hand():
    v = 120 / 3.6                                        # m/s
    return [v / (40 * 10 ** 0.05), v / (40 * 10 ** -0.05)]


provide("07.1", solution=_wavelengths_by_hand,
        wrong=(lambda: [120 / (40 * 10 ** 0.05), 120 / (40 * 10 ** -0.05)],   # km/h not converted
               lambda: _wavelengths_by_hand()[::-1],                          # longest first
               lambda: 120 / 3.6 / 40,                                        # the centre only
               lambda: [80 / 120 * x for x in _wavelengths_by_hand()]))       # the wrong speed


def _log_interpolation():
    lam_250 = 100 / 3.6 / 250                            # m, between the 12.5 cm and 10 cm entries
    return 4.9 + 2.1 * np.log10(lam_250 / 0.10) / np.log10(0.125 / 0.10)


provide("07.2", solution=_log_interpolation,
        wrong=(lambda: _nb07._linear_in_wavelength(100.0, 250.0), lambda: 4.9, lambda: 7.0))


def _band_level_by_trapezoid():
    track = rv.paper_track("floating_slab", "super_elastic")
    centres, lower, upper = rv.third_octave_bands(80, 80)
    f = np.linspace(lower[0], upper[0], 20001)
    h2 = np.abs(rv.transfer_function(track, rv.PAPER_WHEEL, f)) ** 2          # (N/m)^2
    rough = rv.roughness_band_levels((centres, lower, upper), 80 / 3.6)[0]
    return float(rough + 10 * np.log10(np.trapezoid(h2, f) / (upper[0] - lower[0]) * 1e-12))


provide("07.3", solution=_band_level_by_trapezoid,
        wrong=(lambda: _nb07._centre_only(*_nb07._SLAB_SE_80),
               lambda: _nb07._mean_of_modulus(*_nb07._SLAB_SE_80),
               lambda: _band_level_by_trapezoid() + 120.0))

# 07.4: any k_p from about 21.5 to 23.5 MN/m² passes; a round one, so no printed number matches it
provide("07.4", solution=lambda: 23e6,
        wrong=(lambda: 20e6,                        # the super-elastic fastener: 10.3 dB but 3.60 mm
               lambda: 9e6,                         # 19.7 dB, but 5.3 mm
               lambda: 30e6,                        # 3.1 mm, but only 7.3 dB at 100 Hz
               lambda: 100e6,                       # the rail pad itself: 0 dB
               lambda: 23.0))                       # in MN/m², not N/m²

def _bogie_times(factor, rigid=False):
    """The booted sleeper + rail pad's low peak with ``factor`` times the paper's bogie mass, Hz."""
    w = rv.PAPER_WHEEL
    wheel = (rv.Wheel(w.mass + factor * w.bogie_mass) if rigid else
             rv.Wheel(w.mass, factor * w.bogie_mass, w.suspension_stiffness, w.suspension_damping,
                      w.contact_stiffness))
    return _nb07._first_max(_nb07._force_curve(wheel))


provide("07.5", solution=lambda: _bogie_times(2.0),
        wrong=(lambda: _bogie_times(1.0),                  # the paper's bogie: 24.4 Hz
               lambda: _bogie_times(0.0, rigid=True),      # the bare wheel
               lambda: _bogie_times(2.0, rigid=True)))     # rigid wheel + doubled bogie
