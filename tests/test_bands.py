"""One-third-octave bands, the ISO 3095 roughness limit, band force levels and insertion loss."""

import numpy as np
import pytest

import railvib_lib as rv
from railvib_lib import PAPER_WHEEL, paper_track

# IEC 61260-1 nominal mid-band frequencies, 10 Hz to 1 kHz, and (for spot checks) the band edges
NOMINAL = [10, 12.5, 16, 20, 25, 31.5, 40, 50, 63, 80, 100, 125, 160, 200, 250, 315, 400, 500, 630, 800, 1000]


def test_band_centres_and_edges():
    centres, lower, upper = rv.third_octave_bands(10, 1000)
    assert centres.tolist() == NOMINAL
    i = NOMINAL.index(100)
    assert lower[i] == pytest.approx(89.125, abs=1e-3) and upper[i] == pytest.approx(112.202, abs=1e-3)
    i = NOMINAL.index(1000)
    assert lower[i] == pytest.approx(891.25, abs=1e-2) and upper[i] == pytest.approx(1122.02, abs=1e-2)
    # contiguous, and each one-third of a decade... of an octave (base 10: 10^(1/10) per band)
    np.testing.assert_allclose(upper[:-1], lower[1:], rtol=1e-12)
    np.testing.assert_allclose(upper / lower, 10 ** 0.1, rtol=1e-12)
    # exact mid-band frequencies are within 3 % of the nominal labels
    np.testing.assert_allclose(np.sqrt(lower * upper), centres, rtol=0.03)
    assert rv.third_octave_bands(60, 70)[0].tolist() == [63]
    with pytest.raises(ValueError, match="f_high"):
        rv.third_octave_bands(100, 10)


def test_iso3095_limit_table_as_given():
    lam, level = rv.ISO3095_ROUGHNESS_LIMIT
    table = {40: 17.1, 31.5: 15.0, 25: 13.0, 20: 11.0, 16: 9.0, 12.5: 7.0, 10: 4.9, 8: 2.9, 6.3: 0.9, 5: -1.1, 4: -3.2,
             3.15: -5.0, 2.5: -5.6, 2: -6.2, 1.6: -6.8, 1.25: -7.4, 1: -8.0, 0.8: -8.6, 0.63: -9.2, 0.5: -9.8,
             0.4: -10.4, 0.315: -11.0}
    assert len(lam) == len(table)
    for cm, db in table.items():
        j = np.flatnonzero(np.isclose(lam, cm / 100))
        assert len(j) == 1 and level[j[0]] == db


def test_wavelength_to_frequency_mapping():
    bands = rv.third_octave_bands(100, 1000)
    levels = rv.roughness_band_levels(bands, speed=40.0)  # f = v / lambda: 100 Hz <-> 40 cm
    c = bands[0].tolist()
    assert levels[c.index(100)] == pytest.approx(17.1)
    assert levels[c.index(200)] == pytest.approx(11.0)
    assert levels[c.index(1000)] == pytest.approx(-3.2)
    # outside the table: NaN unless asked to extrapolate
    low = rv.third_octave_bands(10, 80)
    assert np.all(np.isnan(rv.roughness_band_levels(low, speed=40.0)))
    ext = rv.roughness_band_levels(low, speed=40.0, extrapolate=True)
    assert np.all(np.isfinite(ext)) and np.all(np.diff(ext) < 0)  # longer wavelengths, more roughness
    assert ext[-1] == pytest.approx(17.1 + (17.1 - 15.0) / np.log10(40 / 31.5) * np.log10(0.5 / 0.4), abs=1e-9)


def test_insertion_loss_of_a_track_against_itself_is_zero():
    bands = rv.third_octave_bands(10, 1000)
    t = paper_track("floating_slab", "super_elastic")
    np.testing.assert_allclose(rv.insertion_loss(t, t, PAPER_WHEEL, bands), 0.0, atol=1e-12)


def test_insertion_loss_is_the_difference_of_band_levels_whatever_the_roughness():
    bands = rv.third_octave_bands(100, 1000)
    track, ref = paper_track("booted_sleeper", "super_elastic"), paper_track("booted_sleeper", "rail_pad")
    il = rv.insertion_loss(track, ref, PAPER_WHEEL, bands)
    lam, lev = rv.ISO3095_ROUGHNESS_LIMIT
    for spectrum in (rv.ISO3095_ROUGHNESS_LIMIT, (lam, lev + 20.0), (lam, lev[::-1])):  # other levels and shapes
        for v in (20.0, 35.0):
            diff = (rv.band_force_levels(ref, PAPER_WHEEL, bands, v, spectrum)
                    - rv.band_force_levels(track, PAPER_WHEEL, bands, v, spectrum))
            ok = np.isfinite(diff)
            assert ok.sum() >= 5
            np.testing.assert_allclose(diff[ok], il[ok], atol=1e-9)


def test_insertion_loss_depends_on_the_band_integration():
    bands = rv.third_octave_bands(10, 1000)
    track, ref = paper_track("booted_sleeper", "super_elastic"), paper_track("booted_sleeper", "rail_pad")
    il = rv.insertion_loss(track, ref, PAPER_WHEEL, bands)
    h = lambda t: np.abs(rv.transfer_function(t, PAPER_WHEEL, bands[0]))  # noqa: E731
    at_centre = 20 * np.log10(h(ref) / h(track))
    assert np.max(np.abs(il - at_centre)) > 0.5  # a band is not its centre frequency (0.86 dB at 20 Hz)
    # ... and a crude band average (2 points) differs from the converged integral near resonances
    crude = rv.insertion_loss(track, ref, PAPER_WHEEL, bands, points=2)
    assert np.max(np.abs(crude - il)) > 0.05
    np.testing.assert_allclose(rv.insertion_loss(track, ref, PAPER_WHEEL, bands, points=96), il, atol=1e-6)


def test_narrow_band_matches_the_single_frequency_ratio():
    f0 = np.array([35.0, 97.0, 180.0, 640.0])
    narrow = (f0, f0 * (1 - 1e-5), f0 * (1 + 1e-5))
    track, ref = paper_track("floating_slab", "super_elastic"), paper_track("floating_slab", "rail_pad")
    expected = 20 * np.log10(rv.transmitted_force(ref, PAPER_WHEEL, f0) / rv.transmitted_force(track, PAPER_WHEEL, f0))
    np.testing.assert_allclose(rv.insertion_loss(track, ref, PAPER_WHEEL, narrow), expected, atol=1e-6)


def test_band_force_level_against_brute_force_average():
    bands = rv.third_octave_bands(63, 250)  # covered by the table at 80 km/h (f >= v / 0.4 m = 56 Hz)
    t = paper_track("booted_sleeper", "rail_pad")
    v = 80 / 3.6
    got = rv.band_force_levels(t, PAPER_WHEEL, bands, v)
    rough = rv.roughness_band_levels(bands, v)
    for i, (lo, hi) in enumerate(zip(bands[1], bands[2])):
        f = np.linspace(lo, hi, 20001)
        mean_h2 = np.trapezoid(rv.transmitted_force(t, PAPER_WHEEL, f, roughness=1.0) ** 2, f) / (hi - lo)
        rms_force = 1e-6 * 10 ** (rough[i] / 20) * np.sqrt(mean_h2)
        assert got[i] == pytest.approx(20 * np.log10(rms_force), abs=1e-6)


def test_bad_input():
    with pytest.raises(ValueError, match="speed"):
        rv.roughness_band_levels(rv.third_octave_bands(10, 100), speed=-3.0)
    with pytest.raises(ValueError, match="quantity"):
        rv.transfer_function(paper_track(), PAPER_WHEEL, [10.0], quantity="noise")
    with pytest.raises(ValueError, match="bands"):
        rv.insertion_loss(paper_track(), paper_track(), PAPER_WHEEL, (1, 2))
