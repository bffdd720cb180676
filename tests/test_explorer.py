"""The pad-stiffness explorer, headless (Agg): controls move the peaks and the lines."""

import re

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
    assert explorer.figure is explorer.lines["pad"].figure
    g = explorer.view.geometry  # where the browser draws: three panels, inside the figure
    assert len(g["panels"]) == 3 and g["width"] == pytest.approx(820) and g["height"] > 300
    for panel in g["panels"]:
        assert 0 <= panel["left"] < panel["right"] <= g["width"]
        assert 0 <= panel["top"] < panel["bottom"] <= g["height"]


M_R = 7850.0 * 7.745e-3  # CHN60, kg/m (E = 2.1e11 Pa, I = 3.217e-5 m^4), typed here
EI_R = 2.1e11 * 3.217e-5


def two_mass_forces(kp, mass, kb, eta, f):
    """(F_pad/F, F_b/F) of the rail mass m_r on k_p(1 + i eta) over ``mass`` on k_b(1 + i eta), per metre:
    [k_p - m_r w^2, -k_p; -k_p, k_p + k_b - mass w^2] x = [1, 0] solved by numpy.linalg.solve (Eq. 12)."""
    w2 = (2 * np.pi * np.atleast_1d(np.asarray(f, dtype=float))) ** 2
    kp, kb = kp * (1 + 1j * eta), kb * (1 + 1j * eta)
    k = np.empty(w2.shape + (2, 2), dtype=complex)
    k[:, 0, 0], k[:, 0, 1], k[:, 1, 0], k[:, 1, 1] = kp - M_R * w2, -kp, -kp, kp + kb - mass * w2
    x = np.linalg.solve(k, np.broadcast_to(np.array([1.0, 0.0], dtype=complex), w2.shape + (2,))[..., None])[..., 0]
    return kp * (x[:, 0] - x[:, 1]), kb * x[:, 1]


def wheel_rail_force(kp, mass, kb, eta, f, roughness=1e-6):
    """|F| of Eq. (17), F = R / (alpha_w + alpha_c + alpha_r), every receptance built here.

    alpha_r: Hetenyi's point receptance beta / (2a) of the rail on k_f (Eq. 4), beta = (a / 4 EI)^(1/4);
    alpha_w: the paper's wheel (M_w 700 kg) on the primary suspension (9.35e5 N/m, 2.5e5 N s/m) under the free
    bogie (800 kg), the [wheel, bogie] 2 x 2 system solved by numpy; alpha_c = 1 / 1140 MN/m.
    """
    w = 2 * np.pi * np.asarray(f, dtype=float)
    w2 = w**2
    kpc, kbc = kp * (1 + 1j * eta), kb * (1 + 1j * eta)
    a = kpc * (kbc - mass * w2) / (kpc + kbc - mass * w2) - M_R * w2
    alpha_r = (a / (4 * EI_R)) ** 0.25 / (2 * a)
    ks = 9.35e5 + 1j * w * 2.5e5
    z = np.empty(w.shape + (2, 2), dtype=complex)
    z[:, 0, 0], z[:, 0, 1], z[:, 1, 0], z[:, 1, 1] = ks - 700.0 * w2, -ks, -ks, ks - 800.0 * w2
    unit = np.broadcast_to(np.array([1.0, 0.0], dtype=complex), w.shape + (2,))
    alpha_w = np.linalg.solve(z, unit[..., None])[:, 0, 0]
    return np.abs(roughness / (alpha_w + 1 / 1.14e9 + alpha_r))


def undamped_two_mass(kp, mass, kb):
    """(lower, upper) natural frequencies, Hz, from scipy.linalg.eigh of K and M (typed here)."""
    from scipy.linalg import eigh

    w2 = eigh(np.array([[kp, -kp], [-kp, kp + kb]]), np.diag([M_R, mass]), eigvals_only=True)
    return np.sqrt(w2) / (2 * np.pi)


def damped_peak(fn, low, high):
    """Frequency of the maximum of fn(f) (a scalar function) in [low, high], Hz, by a bounded Brent search."""
    from scipy.optimize import minimize_scalar

    res = minimize_scalar(lambda x: -fn(x), bounds=(low, high), method="bounded", options={"xatol": 1e-7})
    return res.x


@pytest.mark.parametrize("kp", [20.0, 50.0, 100.0])
def test_pad_slider_moves_the_peaks(explorer, kp):
    """The explorer's peaks and curves against the two-mass system and Eq. (17) solved here with numpy
    (none of the rv.* calls the explorer makes)."""
    before = {name: line.get_ydata().copy() for name, line in explorer.lines.items()}
    explorer.controls["pad_stiffness"].value = 300.0
    explorer.controls["pad_stiffness"].value = kp
    kp_set = explorer.controls["pad_stiffness"].value * 1e6  # the slider's grid point, N/m^2
    mass, kb, eta = 300.0, 25e6, 0.25  # the booted sleeper, the explorer's default
    peaks = explorer.peak_frequencies()
    lower, upper = undamped_two_mass(kp_set, mass, kb)
    pad = lambda x: abs(two_mass_forces(kp_set, mass, kb, eta, x)[0][0])  # noqa: E731
    bearing = lambda x: abs(two_mass_forces(kp_set, mass, kb, eta, x)[1][0])  # noqa: E731
    # the pad-force peak is the upper mode's (damped: just above the undamped frequency); the explorer refines
    # its 0.3 Hz grid by a parabola, good to about 0.001 Hz here
    assert peaks["pad"] == pytest.approx(damped_peak(pad, 0.95 * upper, 1.1 * upper), abs=0.005)
    assert 0 <= peaks["pad"] / upper - 1 < 0.01
    # the highest T_F is near the lower mode (the mass on its bearing)
    assert peaks["infrastructure"] == pytest.approx(damped_peak(bearing, 0.8 * lower, 1.2 * lower), abs=0.005)
    assert peaks["two_mass_estimate"] == pytest.approx(upper, rel=1e-9)
    assert peaks["two_mass_lower"] == pytest.approx(lower, rel=1e-9)
    assert peaks["pad_estimate"] == pytest.approx(np.sqrt(kp_set / M_R) / (2 * np.pi), rel=1e-12)
    assert peaks["mass_spring_estimate"] == pytest.approx(np.sqrt(kb / mass) / (2 * np.pi), rel=1e-12)
    # the lines show the model's curves for this track
    f = explorer.f
    fpad, fb = two_mass_forces(kp_set, mass, kb, eta, f)
    np.testing.assert_allclose(explorer.lines["pad"].get_ydata(), np.abs(fpad), rtol=1e-10)
    np.testing.assert_allclose(explorer.lines["infrastructure"].get_ydata(), np.abs(fb), rtol=1e-10)
    force = wheel_rail_force(kp_set, mass, kb, eta, f)
    np.testing.assert_allclose(explorer.lines["wheel_rail"].get_ydata(), force, rtol=1e-9)
    np.testing.assert_allclose(explorer.lines["transmitted"].get_ydata(), force * np.abs(fb), rtol=1e-9)
    if kp != 100.0:
        assert not np.allclose(before["pad"], explorer.lines["pad"].get_ydata())
    # and what the browser is sent is the same (float32)
    for name, y in (("pad", np.abs(fpad)), ("infrastructure", np.abs(fb)), ("wheel_rail", force),
                    ("transmitted", force * np.abs(fb))):
        np.testing.assert_allclose(explorer.view.curve(name), y, rtol=2e-7)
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
    with_refs = grey_pixels(explorer.view.background)
    explorer.controls["show_references"].value = False
    without = grey_pixels(explorer.view.background)
    explorer.controls["show_references"].value = True
    assert without < 0.8 * with_refs, (without, with_refs)  # the grey curves left the picture
    assert grey_pixels(explorer.view.background) == with_refs  # and came back
    explorer.controls["support"].value = "booted_sleeper"


def test_slider_ranges_keep_the_model_physical(explorer):
    for name in ("pad_stiffness", "mass", "bearing_stiffness"):  # log sliders: min is an exponent
        assert 10 ** explorer.controls[name].min >= 1
    assert explorer.controls["loss_factor"].min > 0
    explorer.controls["loss_factor"].value = -1.0  # clamped by the widget
    assert explorer.controls["loss_factor"].value > 0
    explorer.controls["loss_factor"].value = 0.25


def decode(png: bytes) -> np.ndarray:
    import io

    import matplotlib.image as mimage

    return mimage.imread(io.BytesIO(png), format="png")


def grey_pixels(png: bytes) -> int:
    """Pixels of the paper's grey curves (0.6 grey) in a PNG."""
    img = decode(png)[..., :3]
    return int((np.abs(img - 0.6).max(-1) < 0.06).sum())


def colour_pixels(img, hex_colour, tol=0.12) -> int:
    rgb = np.array([int(hex_colour[i:i + 2], 16) / 255 for i in (1, 3, 5)])
    return int((np.abs(img[..., :3] - rgb).max(-1) < tol).sum())


def test_the_background_is_the_static_layer_and_the_snapshot_adds_the_curves(explorer):
    """The browser draws the live curves over the background: the background must have the
    axes, labels, legend and grey curves but not the live curves; the snapshot (the plain PNG
    for readers without a kernel) has both."""
    g = explorer.view.geometry
    background = decode(explorer.view.background)
    assert background.shape[:2] == (round(2 * g["height"]), round(2 * g["width"]))  # 2 px per px
    snapshot = decode(explorer.snapshot())
    assert snapshot.shape[:2] == (round(g["height"]), round(g["width"]))
    drawn = (background[..., :3] < 0.98).any(-1).sum() / 4
    assert drawn > 20_000  # ticks, labels, legend, grid and grey curves, not only the curves
    blue_bg = colour_pixels(background, "#1f77b4") / 4  # the legend's handles only
    blue_snap = colour_pixels(snapshot, "#1f77b4")
    assert blue_snap > 1000 and blue_bg < 0.2 * blue_snap, (blue_bg, blue_snap)


def test_the_geometry_puts_a_point_where_matplotlib_does(explorer):
    """The browser's transform (live_curves.js: log10 and each panel's box and limits) puts a
    point at the pixel matplotlib's own transData gives: to 0.05 px."""
    g = explorer.view.geometry
    height = explorer.figure.bbox.height
    for panel, ax in zip(g["panels"], explorer._matplotlib().axes):
        (lx0, lx1), (ly0, ly1) = np.log10(panel["xlim"]), np.log10(panel["ylim"])
        for x, y in ((3.0, 0.5), (150.0, 2.0), (40.0, 123.0), (1000.0, 7.0)):
            px = panel["left"] + (np.log10(x) - lx0) / (lx1 - lx0) * (panel["right"] - panel["left"])
            py = panel["bottom"] - (np.log10(y) - ly0) / (ly1 - ly0) * (panel["bottom"] - panel["top"])
            mx, my = ax.transData.transform((x, y))
            assert (px, py) == pytest.approx((mx, height - my), abs=0.05)


def test_the_snapshot_draws_the_pad_peak_dot_where_the_geometry_says(explorer):
    explorer.controls["pad_stiffness"].value = 20.0
    g, img = explorer.view.geometry, decode(explorer.snapshot())
    marker = next(m for m in explorer.view.frame["markers"] if m["name"] == "pad")
    panel = g["panels"][0]
    (lx0, lx1), (ly0, ly1) = np.log10(panel["xlim"]), np.log10(panel["ylim"])
    px = panel["left"] + (np.log10(marker["x"]) - lx0) / (lx1 - lx0) * (panel["right"] - panel["left"])
    py = panel["bottom"] - (np.log10(marker["y"]) - ly0) / (ly1 - ly0) * (panel["bottom"] - panel["top"])
    patch = img[int(py) - 1:int(py) + 2, int(px) - 1:int(px) + 2]
    assert colour_pixels(patch, "#1f77b4") == 9  # the blue dot, 3 x 3 px around its centre
    explorer.controls["pad_stiffness"].value = 100.0


PAPER_TRACKS = [(s, f) for s in ("booted_sleeper", "floating_slab") for f in ("rail_pad", "super_elastic")]


def set_track(explorer, support, fastener):
    """Set the explorer's controls to one of the paper's tracks, as a lecturer would."""
    c = explorer.controls
    c["support"].value = support
    c["mass"].value = rv.SUPPORTS[support]["mass"]
    c["bearing_stiffness"].value = rv.SUPPORTS[support]["bearing"] / 1e6
    c["loss_factor"].value = 0.25
    c["pad_stiffness"].value = rv.FASTENERS[fastener]["pad"] / 1e6


def eigen_frequencies(track):
    """Natural frequencies of rail mass / pad / sleeper mass / bearing from numpy (free bodies typed here), Hz."""
    from scipy.linalg import eigh

    kp, kb = track.pad.stiffness, track.bearing.stiffness
    K = np.array([[kp, -kp], [-kp, kp + kb]])
    M = np.diag([track.rail.mass_per_length, track.mass])
    return np.sqrt(eigh(K, M, eigvals_only=True)) / (2 * np.pi)


@pytest.mark.parametrize("support, fastener", PAPER_TRACKS)
def test_two_mass_estimate_is_the_pad_peak(explorer, support, fastener):
    set_track(explorer, support, fastener)
    p = explorer.peak_frequencies()
    track = rv.paper_track(support, fastener)
    # within 0.5 % of the pad-force peak of the full, damped model on a 0.005 Hz grid
    assert p["two_mass_estimate"] == pytest.approx(fine_peak(track, rv.pad_force_transmissibility), rel=0.005)
    # the upper eigenvalue of the two-mass system, computed independently of the sympy chain
    assert p["two_mass_estimate"] == pytest.approx(eigen_frequencies(track)[1], rel=1e-9)
    # the single-mass estimate stays as it was, and is low
    assert p["pad_estimate"] == pytest.approx(np.sqrt(track.pad.stiffness / rv.CHN60.mass_per_length) / (2 * np.pi))
    assert p["pad_estimate"] < p["two_mass_estimate"]
    # shown in the readout and as a marker line in the figure
    assert "two-mass" in explorer.readout.value
    assert f"{p['two_mass_estimate']:.1f} Hz" in explorer.readout.value
    sent = {v["name"]: v["x"] for v in explorer.view.frame["vlines"]}
    assert sent["two_mass_estimate"] == pytest.approx(p["two_mass_estimate"])
    set_track(explorer, "booted_sleeper", "rail_pad")


def test_the_brief_numbers():
    """Undamped upper frequencies vs the peaks, as the course states them."""
    from railvib_lib.explorer import two_mass_natural_frequencies

    upper = {(s, f): two_mass_natural_frequencies(rv.paper_track(s, f))[1] for s, f in PAPER_TRACKS}
    assert round(upper["booted_sleeper", "rail_pad"], 2) == 224.67
    assert round(upper["booted_sleeper", "super_elastic"], 1) == 102.2
    assert round(upper["floating_slab", "rail_pad"], 1) == 210.3
    assert round(upper["floating_slab", "super_elastic"], 1) == 94.1


@pytest.mark.parametrize("factor", [0.25, 4.0])
def test_the_pad_peak_does_not_depend_on_the_rails_bending(explorer, factor):
    from dataclasses import replace

    set_track(explorer, "booted_sleeper", "super_elastic")
    base = explorer.peak_frequencies()
    other = Explorer(rail=replace(rv.CHN60, youngs_modulus=factor * rv.CHN60.youngs_modulus))
    set_track(other, "booted_sleeper", "super_elastic")
    p = other.peak_frequencies()
    assert p["two_mass_estimate"] == base["two_mass_estimate"]
    assert p["pad"] == pytest.approx(base["pad"], abs=1e-6)
    assert p["infrastructure"] == pytest.approx(base["infrastructure"], abs=1e-6)
    # the change did reach the model: the rail's receptance and the wheel/rail force depend on E_r
    assert not np.isclose(abs(rv.rail_receptance(other.track(), 200.0)),
                          abs(rv.rail_receptance(explorer.track(), 200.0)), rtol=1e-3, atol=0)
    assert not np.allclose(other.lines["wheel_rail"].get_ydata(), explorer.lines["wheel_rail"].get_ydata())
    set_track(explorer, "booted_sleeper", "rail_pad")


def test_the_mass_moves_the_peak_and_the_two_mass_estimate_but_not_sqrt_kp_over_mr(explorer):
    set_track(explorer, "booted_sleeper", "rail_pad")
    seen = []
    for mass in (150.0, 300.0, 1000.0, 3000.0):
        explorer.controls["mass"].value = mass
        seen.append(explorer.peak_frequencies())
    pads = [p["pad"] for p in seen]
    assert np.all(np.diff(pads) < 0) and pads[0] - pads[-1] > 30  # heavier: lower, by tens of Hz
    for p in seen:
        assert p["two_mass_estimate"] == pytest.approx(p["pad"], rel=0.005)
    assert np.ptp([p["pad_estimate"] for p in seen]) == 0
    set_track(explorer, "booted_sleeper", "rail_pad")


def test_static_figure_shows_the_explorers_curves_at_the_two_pads():
    from railvib_lib.explorer import DEFAULT_FREQUENCIES, as_image, static_figure, track_peaks

    fig = static_figure(pads=(100e6, 20e6), support="booted_sleeper")
    left, right = fig.axes
    lines = {line.get_label(): line for line in left.get_lines()}
    for fastener, kp in (("rail_pad", 100), ("super_elastic", 20)):
        track = rv.paper_track("booted_sleeper", fastener)
        np.testing.assert_allclose(lines[f"to the pad, $k_p$ = {kp} MN/m²"].get_ydata(),
                                   rv.pad_force_transmissibility(track, DEFAULT_FREQUENCIES))
        xs = {line.get_xdata()[0] for line in left.get_lines() if line.get_linestyle() == "-."
              and len(line.get_xdata()) == 2}
        assert any(x == pytest.approx(track_peaks(track)["two_mass_estimate"]) for x in xs)
    assert len(right.get_lines()) >= 4
    image = as_image(fig)
    assert image.data[:8] == b"\x89PNG\r\n\x1a\n" and len(image.data) > 50_000


@pytest.mark.parametrize("support", ["booted_sleeper", "floating_slab"])
def test_the_pad_peak_is_the_upper_mode_over_the_whole_slider(explorer, support):
    """Soft pads on the booted sleeper (below about 7.2 MN/m^2) make the LOWER mode's peak of |F_pad/F| the
    higher one; the readout's pad-force peak must still be the pad resonance, the upper mode.

    The damped peak sits above the undamped upper frequency by the damping's shift: at most 2.0 % (at
    5 MN/m^2 on the booted sleeper, where the two modes come close), within 1 % from 8 MN/m^2 up and
    everywhere on the slab."""
    from railvib_lib.explorer import upper_mode_peak

    set_track(explorer, support, "rail_pad")
    slider = explorer.controls["pad_stiffness"]
    for kp in np.geomspace(10 ** slider.min, 10 ** slider.max, 61):
        slider.value = kp
        kp_set = slider.value
        p = explorer.peak_frequencies()
        lower, upper = p["two_mass_lower"], p["two_mass_estimate"]
        off = p["pad"] / upper - 1
        assert 0 <= off < 0.025, (support, kp_set, p["pad"], upper)
        if kp_set >= 8.0 or support == "floating_slab":
            assert off < 0.01, (support, kp_set, p["pad"], upper)
        assert abs(p["pad"] - upper) < abs(p["pad"] - lower)  # never the lower mode
        # the same peak on a 0.005 Hz grid, independently of the explorer's grid and parabola
        track = explorer.track()
        fine = upper_mode_peak(FINE, rv.pad_force_transmissibility(track, FINE), track)
        assert p["pad"] == pytest.approx(fine, abs=0.02)
        assert f"{p['pad']:.1f} Hz" in explorer.readout.value
    set_track(explorer, "booted_sleeper", "rail_pad")


def test_at_the_soft_end_the_readout_names_the_lower_modes_higher_peak(explorer):
    set_track(explorer, "booted_sleeper", "rail_pad")
    explorer.controls["pad_stiffness"].value = 5.0
    p = explorer.peak_frequencies()
    track = explorer.track()
    y = rv.pad_force_transmissibility(track, FINE)
    # the highest |F_pad/F| is the lower mode here (the old, global-maximum reading: 36.0 Hz) ...
    assert FINE[np.argmax(y)] == pytest.approx(p["pad_highest"], abs=0.2)
    assert p["pad_highest"] == pytest.approx(p["two_mass_lower"], rel=0.025)
    # ... while the pad-force peak is the upper mode's, and the readout says both
    assert p["pad"] == pytest.approx(p["two_mass_estimate"], rel=0.025)
    assert f"{p['pad']:.1f} Hz" in explorer.readout.value
    assert f"highest |F_pad/F| at {p['pad_highest']:.1f} Hz" in explorer.readout.value
    explorer.controls["pad_stiffness"].value = 100.0
    assert "highest |F_pad/F|" not in explorer.readout.value  # the same peak on the paper's tracks
    set_track(explorer, "booted_sleeper", "rail_pad")


def test_no_pad_peak_at_the_upper_mode_is_reported_as_none():
    """A bearing far stiffer than the pad: the pad's resonance is the lower mode, and the pad force has no peak
    above sqrt(f_1 f_2). The readout must not invent one."""
    from railvib_lib.explorer import track_peaks

    track = rv.Track(rv.CHN60, rv.Layer(5.4e6, 0.19), 485.0, rv.Layer(419e6, 0.19))
    p = track_peaks(track)
    assert np.isnan(p["pad"]) and np.isfinite(p["pad_highest"])
    assert p["pad_highest"] == pytest.approx(p["two_mass_lower"], rel=0.05)
    from railvib_lib.explorer.readout import readout_html

    assert "none" in readout_html(p)


def test_readout_keeps_its_rows_and_never_prints_nan_or_minus_zero(explorer):
    """The figure under the readout must not jump, and a student must not read "nan" or "-0.0 %"."""
    import re

    rows = []
    for support, kp in (("booted_sleeper", 100.0), ("booted_sleeper", 5.0), ("floating_slab", 5.0)):
        explorer.controls["support"].value = support
        explorer.controls["pad_stiffness"].value = kp
        html = explorer.readout.value
        rows.append(html.count("<tr>"))
        assert not re.search(r"\bnan\b", html.lower()) and "-0.0 %" not in html, (support, kp, html)
    explorer.controls["support"].value = "booted_sleeper"
    explorer.controls["pad_stiffness"].value = 100.0
    assert len(set(rows)) == 1, rows
    # at 5 MN/m^2 on the slab the coupled wheel/track resonance lies below the 30 Hz search limit
    explorer.controls["support"].value = "floating_slab"
    explorer.controls["pad_stiffness"].value = 5.0
    assert not np.isfinite(explorer.peak_frequencies()["wheel_rail"])
    assert "none above 30 Hz" in explorer.readout.value
    # at 5 MN/m^2 on the booted sleeper the highest |F_pad/F| is the lower mode: the extra line says so
    explorer.controls["support"].value = "booted_sleeper"
    assert re.search(r"highest \|F_pad/F\| at [0-9.]+ Hz, the lower mode", explorer.readout.value)
    explorer.controls["pad_stiffness"].value = 100.0
    assert "highest |F_pad/F|" not in explorer.readout.value


def test_a_bad_value_is_refused_and_the_explorer_keeps_working(explorer):
    """NaN typed into a slider must not leave the explorer stuck with stale peaks."""
    explorer.controls["mass"].value = float("nan")
    assert explorer.controls["mass"].value == 300.0  # the last good value is back
    assert "refused" in explorer.readout.value
    explorer.controls["pad_stiffness"].value = 20.0  # and the next change works
    assert abs(explorer.peak_frequencies()["pad"] / 102.4 - 1) < 0.002
    assert "refused" not in explorer.readout.value
    explorer.controls["pad_stiffness"].value = 100.0


@pytest.mark.parametrize("grid", [[], [[1.0, 2.0], [3.0, 4.0]], [600.0, 300.0, 1.0], [0.0, 1.0, 2.0],
                                  [1.0, 2.0], [1.0, float("nan"), 3.0], "1-600"])
def test_bad_frequency_grids_are_refused(grid):
    from railvib_lib.explorer import Explorer

    with pytest.raises(ValueError, match="frequencies"):
        Explorer(frequencies=grid)


def test_random_slider_states_never_show_nan_and_markers_sit_on_their_curves(explorer):
    """320 random states (fixed seed) over the sliders' whole ranges: 80 rounds of moving each of
    the four sliders to a random value, every state checked (each move is one update)."""
    rng = np.random.default_rng(12)
    c = explorer.controls

    def check_state():
        assert not re.search(r"\bnan\b", explorer.readout.value.lower()), explorer.readout.value
        for marker in explorer.view.frame["markers"]:  # as sent to the browser
            if marker["x"] is not None:
                curve = explorer.view.curve(marker["name"])
                assert np.isclose(marker["y"], np.interp(marker["x"], explorer.f, curve), rtol=1e-6)

    for _ in range(80):
        for name in ("pad_stiffness", "mass", "bearing_stiffness"):
            c[name].value = 10 ** rng.uniform(c[name].min, c[name].max)
            check_state()
        c["loss_factor"].value = rng.uniform(c["loss_factor"].min, c["loss_factor"].max)
        check_state()
    for name in ("pad_stiffness", "mass", "bearing_stiffness", "loss_factor"):
        c[name].value = {"pad_stiffness": 100.0, "mass": 300.0, "bearing_stiffness": 25.0, "loss_factor": 0.25}[name]


def test_the_frames_sent_ahead_are_the_frames_the_kernel_then_sends(explorer):
    """The browser draws a key press from the frames sent ahead (LiveCurves.show_ahead) before the
    kernel answers; each must be what the kernel sends when the slider gets there: the same
    curves (to float16's precision), dots, estimate lines and readout."""
    slider = explorer.controls["pad_stiffness"]
    slider.value = 50.0
    ahead = explorer.view.ahead
    data = np.frombuffer(explorer.view.ahead_ydata, dtype=np.float16).astype(float)
    steps = sorted(round(np.log10(e["value"] / 50.0) / slider.step) for e in ahead["entries"])
    assert steps == [-5, -1, 1, 5]  # one arrow key and Page Up/Down, both ways
    assert ahead["frame"] == explorer.view.frame["count"]
    for entry in ahead["entries"]:
        slider.value = entry["value"]
        assert slider.value == pytest.approx(entry["value"], rel=1e-12)  # on the slider's grid
        offset = entry["offset"]
        for s in entry["series"]:
            sent = explorer.view.curve(s["name"])
            n = explorer.f.size if s["grid"] == "grid_forces" else len(explorer.view.grid_decay) // 4
            if sent is None:
                assert not s["visible"]
            else:
                np.testing.assert_allclose(data[offset:offset + n], np.minimum(sent, 6e4), rtol=1e-3)
            offset += n
        for a, b in zip(entry["markers"], explorer.view.frame["markers"], strict=True):
            assert a["name"] == b["name"] and a["colour"] == b["colour"]
            assert (a["x"], a["y"]) == pytest.approx((b["x"], b["y"]), rel=1e-9)
        assert [v["x"] for v in entry["vlines"]] == pytest.approx(
            [v["x"] for v in explorer.view.frame["vlines"]])
        assert entry["readout"] == explorer.readout.value
        slider.value = 50.0
    slider.value = 100.0


def test_a_support_that_is_not_a_preset_is_refused_and_the_explorer_keeps_working():
    """issue 24, item 10: support = None used to raise a KeyError, then every slider change."""
    e = Explorer()
    e.controls["support"].value = None
    assert e.controls["support"].value == "booted_sleeper"
    assert "refused" in e.readout.value
    e.controls["pad_stiffness"].value = 20.0
    assert abs(e.peak_frequencies()["pad"] / 102.4 - 1) < 0.002
    e.close()


def test_close_frees_every_widget():
    """issue 24, item 11: close() closes every widget of the explorer (their comms go), layouts
    and styles included, so that nothing keeps them registered."""
    from railvib_lib.explorer.app import _all_widgets

    e = Explorer()
    widgets = _all_widgets(e.widget)
    assert len(widgets) > 20 and all(w.comm is not None for w in widgets)
    assert e.view in widgets and all(c in widgets for c in e.controls.values())
    e.close()
    assert all(w.comm is None for w in widgets)
