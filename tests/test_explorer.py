"""The pad-stiffness explorer, headless (Agg): controls move the peaks and the lines."""

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import railvib_lib as rv  # noqa: E402
from railvib_lib.explorer import Explorer  # noqa: E402

FINE = np.linspace(1.0, 600.0, 119801)  # 0.005 Hz


@pytest.fixture(scope="module")
def explorer():
    return Explorer()


def fine_peak(track, fn):
    return FINE[np.argmax(fn(track, FINE))]


def test_defaults(explorer):
    assert len(explorer.f) == 2000 and explorer.f[0] == 1.0 and explorer.f[-1] == 600.0
    c = explorer.controls
    assert c["pad_stiffness"].value == pytest.approx(100.0)
    assert c["support"].value == "booted_sleeper"
    assert 4 < 10 ** c["pad_stiffness"].min < 6 and 400 < 10 ** c["pad_stiffness"].max < 600  # a log slider
    assert {"pad_stiffness", "support", "mass", "bearing_stiffness", "loss_factor", "show_references"} <= set(c)
    assert explorer.figure is explorer.axes[0].figure


@pytest.mark.parametrize("kp", [20.0, 50.0, 100.0])
def test_pad_slider_moves_the_peaks(explorer, kp):
    before = {name: line.get_ydata().copy() for name, line in explorer.lines.items()}
    explorer.controls["pad_stiffness"].value = 300.0
    explorer.controls["pad_stiffness"].value = kp
    kp_set = explorer.controls["pad_stiffness"].value
    track = rv.Track(rv.CHN60, rv.Layer(kp_set * 1e6, 0.25), 300.0, rv.Layer(25e6, 0.25))
    peaks = explorer.peak_frequencies()
    step = explorer.f[1] - explorer.f[0]
    assert peaks["pad"] == pytest.approx(fine_peak(track, rv.pad_force_transmissibility), abs=step / 2)
    assert peaks["infrastructure"] == pytest.approx(fine_peak(track, rv.force_transmissibility), abs=step / 2)
    assert peaks["pad_estimate"] == pytest.approx(np.sqrt(kp_set * 1e6 / rv.CHN60.mass_per_length) / (2 * np.pi))
    assert peaks["mass_spring_estimate"] == pytest.approx(rv.natural_frequency(track))
    # the lines show exactly the library's curves for this track
    np.testing.assert_allclose(explorer.lines["pad"].get_ydata(), rv.pad_force_transmissibility(track, explorer.f))
    np.testing.assert_allclose(explorer.lines["transmitted"].get_ydata(),
                               rv.transmitted_force(track, rv.PAPER_WHEEL, explorer.f))
    if kp != 100.0:
        assert not np.allclose(before["pad"], explorer.lines["pad"].get_ydata())
    assert f"{peaks['pad']:.1f} Hz" in explorer.readout.value


def test_pad_peak_slides_from_about_200_to_about_100_hz(explorer):
    explorer.controls["pad_stiffness"].value = 100.0
    stiff = explorer.peak_frequencies()["pad"]
    explorer.controls["pad_stiffness"].value = 20.0
    soft = explorer.peak_frequencies()["pad"]
    assert 190 < stiff < 240 and 85 < soft < 115


def test_support_preset_and_other_controls(explorer):
    explorer.controls["pad_stiffness"].value = 100.0
    explorer.controls["support"].value = "floating_slab"
    assert explorer.controls["mass"].value == pytest.approx(1000.0)
    assert explorer.controls["bearing_stiffness"].value == pytest.approx(15.0)
    assert explorer.peak_frequencies()["infrastructure"] == pytest.approx(
        fine_peak(rv.paper_track("floating_slab", "rail_pad"), rv.force_transmissibility), abs=0.2)
    explorer.controls["loss_factor"].value = 0.1
    sharp = explorer.lines["pad"].get_ydata().max()
    explorer.controls["loss_factor"].value = 0.25
    assert sharp > explorer.lines["pad"].get_ydata().max()
    explorer.controls["show_references"].value = False
    assert not any(line.get_visible() for line in explorer._ref.values())
    explorer.controls["show_references"].value = True
    assert all(line.get_visible() for line in explorer._ref.values())
    explorer.controls["support"].value = "booted_sleeper"


def test_slider_ranges_keep_the_model_physical(explorer):
    for name in ("pad_stiffness", "mass", "bearing_stiffness"):  # log sliders: min is an exponent
        assert 10 ** explorer.controls[name].min >= 1
    assert explorer.controls["loss_factor"].min > 0
    explorer.controls["loss_factor"].value = -1.0  # clamped by the widget
    assert explorer.controls["loss_factor"].value > 0
    explorer.controls["loss_factor"].value = 0.25


def test_figure_renders_the_static_layer_and_the_lines(explorer, tmp_path):
    """The cached static layer (axes, ticks, legend) must be in every rendering, PNG and PDF."""
    import matplotlib.image as mimage

    explorer.figure.canvas.draw()
    buf = np.asarray(explorer.figure.canvas.buffer_rgba())
    drawn = (buf[..., :3] < 250).any(-1).sum()
    for dpi in (72, 150):
        path = tmp_path / f"e{dpi}.png"
        explorer.figure.savefig(path, dpi=dpi)
        img = mimage.imread(path)
        assert (img[..., :3] < 0.98).any(-1).sum() > 0.5 * drawn * (dpi / 100) ** 2
    explorer.figure.savefig(tmp_path / "e.pdf")
    assert (tmp_path / "e.pdf").stat().st_size > 10_000
    # the cached route paints exactly what a full render of every artist paints
    first = buf.copy()
    explorer.figure.canvas.draw()
    cached = np.asarray(explorer.figure.canvas.buffer_rgba()).copy()
    explorer._background.invalidate()
    explorer.figure.canvas.draw()
    fresh = np.asarray(explorer.figure.canvas.buffer_rgba()).copy()
    assert np.array_equal(first, cached) and np.array_equal(cached, fresh)
    assert drawn > 20_000  # ticks, labels, legend and grid, not only the curves
