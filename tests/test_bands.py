"""One-third-octave bands, the ISO 3095 roughness limit, band force levels and insertion loss."""

import numpy as np
import pytest

import railvib_lib as rv
from railvib_lib import PAPER_WHEEL, paper_track
from test_track import closed_form_receptances, layers, rail_mass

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


# ------------------------------------------------------------------ an independent transfer function
def wheel_receptance_here(wheel, w):
    """alpha_w of the wheel M_w on the suspension s = k_s + i omega c_s carrying the bogie M_B, by hand:
    the bogie's equation M_B (-w^2) X_B = s (X_w - X_B) gives the suspension force s X_w (-M_B w^2) / (s - M_B w^2)."""
    s = wheel.suspension_stiffness + 1j * w * wheel.suspension_damping
    bogie = s * (-wheel.bogie_mass * w**2) / (s - wheel.bogie_mass * w**2) if wheel.bogie_mass else 0.0
    return 1.0 / (-wheel.mass * w**2 + bogie)


def transfer_here(track, wheel, f, quantity):
    """F/R (interaction) or F_b/R (transmitted), N/m, with no railvib_lib call: Eq. (17) from the wheel
    above, the contact spring 1/k_H and Hetenyi's rail receptance (test_track's closed form); the
    transmitted force from the total bearing force k_b int X_s dz = k_b (k_p / D) int X_r dz, where
    int X_r dz = 1 / (k_f - m_r w^2) is the kappa = 0 value of the rail's wavenumber receptance."""
    w, kp, kb, d = layers(track, f)
    xr, _ = closed_form_receptances(track, f, 0.0)
    force = 1.0 / (wheel_receptance_here(wheel, w) + xr + 1.0 / wheel.contact_stiffness)
    if quantity == "interaction":
        return force
    kf = kp * (kb - track.mass * w**2) / d
    return force * kb * (kp / d) / (kf - rail_mass(track.rail) * w**2)


def band_mean_square_here(track, wheel, lo, hi, quantity, n=4001):
    """<|H|^2> over [lo, hi] by the trapezoid rule on n points, (N/m)^2."""
    f = np.linspace(lo, hi, n)
    return np.trapezoid(np.abs(transfer_here(track, wheel, f, quantity)) ** 2, f) / (hi - lo)


def roughness_level_here(spectrum, wavelength):
    """The spectrum (wavelengths in m, dB re 1 um) read at one wavelength, linear in log10(lambda)."""
    lam, lev = (np.asarray(a, dtype=float) for a in spectrum)
    order = np.argsort(lam)
    return float(np.interp(np.log10(wavelength), np.log10(lam[order]), lev[order]))


PAIRS = [("booted_sleeper", "super_elastic", "rail_pad"), ("floating_slab", "super_elastic", "rail_pad"),
         ("floating_slab", "rail_pad", "super_elastic")]


def test_the_transfer_function_here_is_the_library_one():
    """The hand-built H above is itself checked at single frequencies, so that a failure below is in the bands."""
    f = np.array([1.0, 8.0, 31.5, 97.0, 210.0, 640.0, 1000.0])
    for support, fastener, _ in PAIRS:
        t = paper_track(support, fastener)
        for quantity in ("transmitted", "interaction"):
            got = rv.transfer_function(t, PAPER_WHEEL, f, quantity)
            here = transfer_here(t, PAPER_WHEEL, f, quantity)
            np.testing.assert_allclose(np.abs(got), np.abs(here), rtol=1e-9)
        # ... and so are the wheel module's own functions, for a roughness of 1 m
        np.testing.assert_allclose(rv.interaction_force(t, PAPER_WHEEL, f, roughness=1.0),
                                   transfer_here(t, PAPER_WHEEL, f, "interaction"), rtol=1e-9)
        np.testing.assert_allclose(rv.transmitted_force(t, PAPER_WHEEL, f, roughness=1.0),
                                   np.abs(transfer_here(t, PAPER_WHEEL, f, "transmitted")), rtol=1e-9)


@pytest.mark.parametrize("quantity", ["transmitted", "interaction"])
def test_insertion_loss_against_an_independent_band_average(quantity):
    """IL = 10 log10(<|H_ref|^2> / <|H|^2>) in each band, both averages by the trapezoid rule of H built here."""
    bands = rv.third_octave_bands(10, 1000)
    for support, fastener, reference in PAIRS:
        t, ref = paper_track(support, fastener), paper_track(support, reference)
        il = rv.insertion_loss(t, ref, PAPER_WHEEL, bands, quantity)
        expected = [10 * np.log10(band_mean_square_here(ref, PAPER_WHEEL, lo, hi, quantity)
                                  / band_mean_square_here(t, PAPER_WHEEL, lo, hi, quantity))
                    for lo, hi in zip(bands[1], bands[2])]
        np.testing.assert_allclose(il, expected, atol=1e-4)
        assert np.max(np.abs(il)) > 3.0  # the two tracks differ by several dB somewhere: not a 0 = 0 test


def test_insertion_loss_vanishes_where_the_wheel_mass_governs():
    """A known answer: far below the track's resonances the wheel's inertia sets the contact force,
    F = R / (alpha_w + alpha_r + alpha_c) -> R / alpha_w whatever the track (|alpha_w| ~ 1 / (M omega^2)
    grows without bound while alpha_r and alpha_c stay finite), and F_b / F -> 1. So every IL tends to 0 dB,
    and its leading term is proportional to omega^2: IL / f_c^2 is the same in each band near 1 Hz."""
    bands = rv.third_octave_bands(1, 2)
    for support, fastener, reference in PAIRS:
        t, ref = paper_track(support, fastener), paper_track(support, reference)
        for quantity in ("transmitted", "interaction"):
            il = rv.insertion_loss(t, ref, PAPER_WHEEL, bands, quantity)
            assert np.all(np.abs(il) < 0.05) and abs(il[0]) < 0.01, (support, quantity, il)
            np.testing.assert_allclose(il / bands[0] ** 2, il[0] / bands[0][0] ** 2, rtol=0.05)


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
    expected = 20 * np.log10(np.abs(transfer_here(ref, PAPER_WHEEL, f0, "transmitted"))
                             / np.abs(transfer_here(track, PAPER_WHEEL, f0, "transmitted")))
    np.testing.assert_allclose(rv.insertion_loss(track, ref, PAPER_WHEEL, narrow), expected, atol=1e-6)


@pytest.mark.parametrize("quantity", ["transmitted", "interaction"])
def test_band_levels_against_an_independent_route_whatever_the_roughness(quantity):
    """L = L_R(v / f_c) + 10 log10(<|H|^2> 1e-12) for each track, with the roughness read here and H built here;
    so the insertion loss, whatever the roughness's level and shape, is their difference."""
    bands = rv.third_octave_bands(100, 1000)
    track, ref = paper_track("booted_sleeper", "super_elastic"), paper_track("booted_sleeper", "rail_pad")
    il = rv.insertion_loss(track, ref, PAPER_WHEEL, bands, quantity)
    lam, lev = rv.ISO3095_ROUGHNESS_LIMIT
    for spectrum in (rv.ISO3095_ROUGHNESS_LIMIT, (lam, lev + 20.0), (lam, lev[::-1])):  # other levels and shapes
        for v in (20.0, 35.0):
            levels = {}
            for name, t in (("track", track), ("ref", ref)):
                levels[name] = rv.band_force_levels(t, PAPER_WHEEL, bands, v, spectrum, quantity=quantity)
                for i, (fc, lo, hi) in enumerate(zip(*bands)):
                    if not lam.min() <= v / fc <= lam.max():
                        assert np.isnan(levels[name][i])
                        continue
                    expected = (roughness_level_here(spectrum, v / fc)
                                + 10 * np.log10(band_mean_square_here(t, PAPER_WHEEL, lo, hi, quantity) * 1e-12))
                    assert levels[name][i] == pytest.approx(expected, abs=1e-4)
            diff = levels["ref"] - levels["track"]
            ok = np.isfinite(diff)
            assert ok.sum() >= 5
            np.testing.assert_allclose(diff[ok], il[ok], atol=1e-9)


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
