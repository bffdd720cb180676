"""The explorer's decay view (issue 14): the track decay rate and the rail-noise cost of the pad."""

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import railvib_lib as rv  # noqa: E402
from railvib_lib.explorer import (DECAY_FREQUENCIES, Explorer, rail_noise_power,  # noqa: E402
                                  with_rail_damping)


@pytest.fixture(scope="module")
def explorer():
    return Explorer()


def _pixels(explorer):
    """What the browser shows: the static layer and the live curves (the snapshot PNG)."""
    import io

    import matplotlib.image as mimage

    return mimage.imread(io.BytesIO(explorer.snapshot()), format="png")


def test_the_toggle_swaps_only_the_right_panel(explorer):
    forces = _pixels(explorer)
    explorer.controls["view"].value = "decay"
    decay = _pixels(explorer)
    explorer.controls["view"].value = "forces"
    again = _pixels(explorer)
    half = forces.shape[1] // 2
    rows = int(explorer.view.geometry["panels"][0]["bottom"]) + 30  # above the legend, which changes
    assert np.array_equal(forces[:rows, :half - 20], decay[:rows, :half - 20])  # the left panel stays
    assert (forces[:, half + 20:] != decay[:, half + 20:]).any(axis=-1).mean() > 0.02
    assert np.array_equal(forces, again)  # and back, pixel for pixel (the cached background follows)


@pytest.mark.parametrize("support", ["booted_sleeper", "floating_slab"])
def test_noise_change_is_zero_at_the_paper_rail_pad_and_a_weighted_mean_of_the_band_changes(explorer, support):
    c = explorer.controls
    c["support"].value = support
    c["pad_stiffness"].value = 100.0
    assert abs(explorer.decay_numbers()["noise_change"]) < 1e-9
    c["pad_stiffness"].value = 20.0
    change = explorer.decay_numbers()["noise_change"]
    # independent route: the library's per-band changes (railvib_lib.decay); the change of the sum
    # over the bands is a weighted mean of the bands' changes, so it lies between them
    soft = with_rail_damping(rv.paper_track(support, "super_elastic"))
    stiff = with_rail_damping(rv.paper_track(support, "rail_pad"))
    per_band = rv.rail_sound_power_change(soft, stiff, rv.PAPER_WHEEL, bands=rv.third_octave_bands(250, 2000))
    assert per_band.min() < change < per_band.max(), (change, per_band)
    assert change > 0.5  # the soft pad costs rail noise
    c["pad_stiffness"].value = 100.0
    c["support"].value = "booted_sleeper"


def test_a_softer_pad_lowers_the_decay_rate_above_the_pad_resonance(explorer):
    c = explorer.controls
    band = (DECAY_FREQUENCIES > 400) & (DECAY_FREQUENCIES < 2000)
    c["view"].value = "decay"  # the curve is computed while it is shown
    c["pad_stiffness"].value = 100.0
    stiff = explorer.view.curve("decay")[band].copy()  # as sent to the browser
    c["pad_stiffness"].value = 20.0
    soft = explorer.view.curve("decay")[band].copy()
    assert np.all(soft < stiff)
    # and at the paper's super-elastic fastener the explorer's curve is the library's decay rate
    paper = with_rail_damping(rv.paper_track("booted_sleeper", "super_elastic"))
    np.testing.assert_allclose(explorer.view.curve("decay"), rv.track_decay_rate(paper, DECAY_FREQUENCIES),
                               rtol=2e-7)
    c["view"].value = "forces"
    assert explorer.view.curve("decay") is None  # not computed while hidden
    c["view"].value = "decay"
    c["pad_stiffness"].value = 100.0
    c["view"].value = "forces"


def test_the_readout_reports_the_noise_cost(explorer):
    explorer.controls["pad_stiffness"].value = 20.0
    assert "rail noise" in explorer.readout.value
    assert f"{explorer.decay_numbers()['noise_change']:+.1f} dB" in explorer.readout.value
    explorer.controls["pad_stiffness"].value = 100.0
    assert "+0.0 dB" in explorer.readout.value


def test_rail_noise_power_converges_with_its_points():
    track = with_rail_damping(rv.paper_track())
    fine = rail_noise_power(track, points=2000)
    assert abs(rail_noise_power(track) / fine - 1) < 1e-4
