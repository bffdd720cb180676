"""Issue 13 (hardening) for parameters.py, track.py and wheel.py.

Each test names the item of the issue it guards. Expected values come from limits,
closed forms or identities, not from arrays the library produced (except item 1, whose
point is that every shape of input gives the same numbers as the 1-D/1-D grid).
"""

import math
import warnings
from fractions import Fraction

import numpy as np
import pytest

import railvib_lib as rv
from railvib_lib import CHN60, PAPER_WHEEL, Layer, Rail, Track, Wheel, paper_track

TRACK = paper_track("booted_sleeper", "rail_pad")


@pytest.fixture(autouse=True)
def no_runtime_warnings():
    """Every test here runs as with ``-W error``: a RuntimeWarning (overflow, invalid value) fails it."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


# --------------------------------------------------------------------------- item 1: output shapes
# The rule (track.py docstring): the result has shape f.shape + z.shape; a numpy scalar for ().
F_GRID = np.array([5.0, 80.0, 230.0])  # the scalar cases use F_GRID[1]
Z_GRID = np.array([0.0, 0.7, 2.0])  # the scalar cases use Z_GRID[1]
F_CASES = {"scalar": (80.0, 1), "0-d": (np.array(80.0), 1), "1-D": (F_GRID, slice(None)),
           "1-element": (F_GRID[1:2], slice(1, 2)), "empty": (np.array([]), slice(0, 0))}
Z_CASES = {"scalar": (0.7, 1), "0-d": (np.array(0.7), 1), "1-D": (Z_GRID, slice(None)),
           "1-element": (Z_GRID[1:2], slice(1, 2)), "empty": ([], slice(0, 0))}

WITH_Z = {
    "rail_receptance": lambda f, z: rv.rail_receptance(TRACK, f, z),
    "rail_receptance timoshenko": lambda f, z: rv.rail_receptance(TRACK, f, z, beam="timoshenko"),
    "mass_receptance": lambda f, z: rv.mass_receptance(TRACK, f, z),
    "force_transmissibility_density": lambda f, z: rv.force_transmissibility_density(TRACK, f, z),
}
WITHOUT_Z = {
    "foundation_stiffness": lambda f: rv.foundation_stiffness(TRACK, f),
    "wavenumbers k1": lambda f: rv.wavenumbers(TRACK, f)[0],
    "wavenumbers k2": lambda f: rv.wavenumbers(TRACK, f)[1],
    "force_ratios pad": lambda f: rv.force_ratios(TRACK, f)[0],
    "force_ratios bearing": lambda f: rv.force_ratios(TRACK, f)[1],
    "force_transmissibility": lambda f: rv.force_transmissibility(TRACK, f),
    "pad_force_transmissibility": lambda f: rv.pad_force_transmissibility(TRACK, f),
    "wheel_receptance": lambda f: rv.wheel_receptance(PAPER_WHEEL, f),
    "wheel_dynamic_stiffness": lambda f: rv.wheel_dynamic_stiffness(PAPER_WHEEL, f),
    "interaction_force": lambda f: rv.interaction_force(TRACK, PAPER_WHEEL, f),
    "transmitted_force": lambda f: rv.transmitted_force(TRACK, PAPER_WHEEL, f),
    "Layer.dynamic_stiffness": lambda f: Layer(1e7, 0.1, 1e4).dynamic_stiffness(f),
}


def check_output(got, expected):
    """Same shape and numbers as the grid; an ndarray, or a numpy scalar for shape ()."""
    expected = np.asarray(expected)
    assert np.shape(got) == expected.shape
    if expected.ndim == 0:
        assert isinstance(got, np.generic) and not isinstance(got, np.ndarray), type(got)
    else:
        assert isinstance(got, np.ndarray), type(got)
    assert np.asarray(got).dtype in (np.complex128, np.float64)
    np.testing.assert_allclose(got, expected, rtol=1e-13, atol=0)


@pytest.mark.parametrize("fn", list(WITH_Z), ids=list(WITH_Z))
@pytest.mark.parametrize("fcase", list(F_CASES))
@pytest.mark.parametrize("zcase", list(Z_CASES))
def test_item1_every_shape_of_f_and_z_is_a_slice_of_the_grid(fn, fcase, zcase):
    grid = WITH_Z[fn](F_GRID, Z_GRID)
    assert grid.shape == (3, 3)
    (f, fi), (z, zi) = F_CASES[fcase], Z_CASES[zcase]
    check_output(WITH_Z[fn](f, z), grid[fi, zi])


@pytest.mark.parametrize("fn", list(WITHOUT_Z), ids=list(WITHOUT_Z))
@pytest.mark.parametrize("fcase", list(F_CASES))
def test_item1_every_shape_of_f_is_a_slice_of_the_1d_result(fn, fcase):
    grid = WITHOUT_Z[fn](F_GRID)
    assert grid.shape == (3,)
    f, fi = F_CASES[fcase]
    check_output(WITHOUT_Z[fn](f), grid[fi])


def test_item1_the_example_of_the_issue():
    xs = rv.mass_receptance(TRACK, 50.0, [0.0, 1.0])
    assert xs.shape == (2,)
    assert rv.force_transmissibility_density(TRACK, np.array(50.0), [0.0, 1.0]).shape == (2,)
    # X_s = k_p / D X_r (Eq. 11), with D from the paper's numbers
    w2 = (2 * np.pi * 50.0) ** 2
    kp, kb = 100e6 * (1 + 0.25j), 25e6 * (1 + 0.25j)
    np.testing.assert_allclose(xs, kp / (kp + kb - 300.0 * w2) * rv.rail_receptance(TRACK, 50.0, [0.0, 1.0]))


# --------------------------------------------------------------------------- item 5: blocked resonance
UNDAMPED = Track(CHN60, Layer(1e8), 300.0, Layer(25e6))
F_BLOCKED = np.sqrt((1e8 + 25e6) / 300.0) / (2 * np.pi)
NEAR = F_BLOCKED * np.array([1 - 1e-7, 1 + 1e-7])


def test_item5_the_frequency_is_exactly_on_the_resonance():
    assert (1e8 + 25e6) - 300.0 * (2 * np.pi * F_BLOCKED) ** 2 == 0  # D = 0 in floating point


def point_receptance_magnitude(track, f):
    """|X_r(0)| = sqrt(2) / (4 (E I)^(1/4) |m_r w^2 - k_f|^(3/4)) for an Euler rail on any foundation.

    (With k2 = -i k1, X_r(0) = (1/k1 - 1/k2) / (4 E I k1^2), |1/k1 - 1/k2| = sqrt(2)/|k1|.)
    """
    w2 = (2 * np.pi * np.asarray(f)) ** 2
    kp, kb = track.pad.stiffness, track.bearing.stiffness
    kf = kp * (kb - track.mass * w2) / (kp + kb - track.mass * w2)
    ei = track.rail.bending_stiffness
    return np.sqrt(2) / (4 * ei**0.25 * np.abs(track.rail.mass_per_length * w2 - kf) ** 0.75)


@pytest.mark.parametrize("beam", ["euler", "timoshenko"])
def test_item5_the_rail_is_held_still(beam):
    """k_f -> infinity: X_r -> 0, for a scalar or an array f, at the load and away from it."""
    assert rv.rail_receptance(UNDAMPED, F_BLOCKED, beam=beam) == 0
    assert np.all(rv.rail_receptance(UNDAMPED, [10.0, F_BLOCKED], [0.0, 1.0], beam=beam)[1] == 0)
    # ... which is the limit: on both sides it shrinks towards 0 with the distance to the resonance
    typical = np.abs(rv.rail_receptance(UNDAMPED, F_BLOCKED * np.array([0.8, 1.2]), beam=beam)).min()
    near = np.abs(rv.rail_receptance(UNDAMPED, NEAR, beam=beam))
    nearer = np.abs(rv.rail_receptance(UNDAMPED, F_BLOCKED * np.array([1 - 1e-9, 1 + 1e-9]), beam=beam))
    assert np.all(near < 1e-2 * typical) and np.all(nearer < 0.2 * near)


def test_item5_the_approach_follows_the_closed_form():
    """Near the resonance |X_r(0)| follows the closed form, and so tends to 0 as |D|^(3/4)."""
    for rel in (1e-3, 1e-5, 1e-7):
        f = F_BLOCKED * np.array([1 - rel, 1 + rel])
        np.testing.assert_allclose(np.abs(rv.rail_receptance(UNDAMPED, f)), point_receptance_magnitude(UNDAMPED, f),
                                   rtol=1e-6)


def wheel_stiffness(wheel, f):
    """K_w = -M_w w^2 + K_ps K_B / (K_ps + K_B), the wheel and bogie on the suspension (solved by hand)."""
    w = 2 * np.pi * np.asarray(f)
    ks, kb = wheel.suspension_stiffness + 1j * w * wheel.suspension_damping, -wheel.bogie_mass * w**2
    return -wheel.mass * w**2 + ks * kb / (ks + kb)


def test_item5_the_interaction_force_is_finite_and_continuous():
    kw = wheel_stiffness(PAPER_WHEEL, F_BLOCKED)
    limit = 1e-6 * kw / (1 + kw / PAPER_WHEEL.contact_stiffness)  # alpha_r = 0: the wheel on the contact spring
    assert rv.interaction_force(UNDAMPED, PAPER_WHEEL, F_BLOCKED) == pytest.approx(limit, rel=1e-12)
    assert rv.interaction_force(UNDAMPED, PAPER_WHEEL, [10.0, F_BLOCKED])[1] == pytest.approx(limit, rel=1e-12)
    # the values at f (1 -+ 1e-7) differ from the limit by the rail's |D|^(3/4) ~ 1e-4 of the wheel's receptance
    np.testing.assert_allclose(rv.interaction_force(UNDAMPED, PAPER_WHEEL, NEAR), limit, rtol=2e-4)
    # the total forces are those of the two-mass system: F_pad = F, F_b = -k_b F / k_p
    pad, bearing = rv.force_ratios(UNDAMPED, F_BLOCKED)
    assert pad == pytest.approx(1.0, rel=1e-12) and bearing == pytest.approx(-0.25, rel=1e-12)
    assert rv.transmitted_force(UNDAMPED, PAPER_WHEEL, F_BLOCKED) == pytest.approx(0.25 * abs(limit), rel=1e-12)


@pytest.mark.parametrize("f", [F_BLOCKED, np.array(F_BLOCKED), [10.0, F_BLOCKED]], ids=["scalar", "0-d", "1-D"])
@pytest.mark.parametrize("fn", [rv.foundation_stiffness, rv.wavenumbers])
def test_item5_k_f_and_the_wavenumbers_are_unbounded_and_say_why(fn, f):
    with pytest.raises(ValueError, match=r"blocked resonance, k_p \+ k_b = rho_l omega\^2 = 1\.25e\+08.*unbounded"):
        fn(UNDAMPED, f)


@pytest.mark.parametrize("f", [F_BLOCKED, np.array(F_BLOCKED), [10.0, F_BLOCKED]], ids=["scalar", "0-d", "1-D"])
@pytest.mark.parametrize("z", [0.0, 1.0, [0.0, 1.0]])
@pytest.mark.parametrize("fn", [rv.mass_receptance, rv.force_transmissibility_density])
def test_item5_the_mass_layer_has_no_limit_and_says_why(fn, f, z):
    with pytest.raises(ValueError, match="blocked resonance.*X_s is unbounded at the load.*no limit"):
        fn(UNDAMPED, f, z)


def test_item5_the_mass_layer_really_has_no_limit():
    """X_s = k_p X_r / D ~ |D|^(3/4) / |D|: it grows as |D|^(-1/4) at the load; below the resonance also at 1 m."""
    def xs(rel, z):
        return np.abs(rv.mass_receptance(UNDAMPED, F_BLOCKED * (1 + np.array(rel)), z))

    assert np.all(xs([-1e-9, 1e-9], 0.0) / xs([-1e-7, 1e-7], 0.0) == pytest.approx(100**0.25, rel=1e-3))
    assert xs(-1e-9, 1.0) / xs(-1e-7, 1.0) == pytest.approx(100**0.25, rel=1e-3)  # an ever shorter wave
    assert xs(1e-7, 1.0) < 1e-20  # ... while above it decays ever faster
    # ... yet its integral along the rail, int X_s dz = (k_p / D) int X_r dz = k_p / Delta, stays finite
    assert rv.force_ratios(UNDAMPED, F_BLOCKED)[1] / 25e6 == pytest.approx(-1 / 1e8, rel=1e-12)


def exact_frequency(condition, f0):
    """The float nearest f0 where condition(f) holds exactly (for exact singular points)."""
    for j in sorted(range(-200, 201), key=abs):
        f = f0 + j * np.spacing(f0)
        if condition(f):
            return f
    pytest.skip("no frequency found where the singular condition holds exactly in floating point")


# an undamped bogie on an undamped suspension, exactly at M_B w^2 = k_ps: the wheel is held (K_w infinite)
F_BOGIE = 5.0
HELD = Wheel(700.0, bogie_mass=800.0, suspension_stiffness=800.0 * (2 * np.pi * F_BOGIE) ** 2,
             suspension_damping=0.0)


def test_item5_the_wheel_held_by_its_bogie():
    assert HELD.suspension_stiffness - HELD.bogie_mass * (2 * np.pi * F_BOGIE) ** 2 == 0
    assert rv.wheel_receptance(HELD, F_BOGIE) == 0  # the limit of 1/K_w
    near = F_BOGIE * np.array([1 - 1e-7, 1 + 1e-7])
    np.testing.assert_allclose(rv.wheel_receptance(HELD, near), 1 / wheel_stiffness(HELD, near), rtol=1e-6)
    assert np.all(np.abs(rv.wheel_receptance(HELD, near)) < 1e-6 * abs(rv.wheel_receptance(HELD, 1.2 * F_BOGIE)))
    with pytest.raises(ValueError, match="bogie is exactly at its resonance.*K_w is unbounded"):
        rv.wheel_dynamic_stiffness(HELD, [1.0, F_BOGIE])
    # the contact force: F = R / (alpha^c + alpha^r), the limit of R K_w / (1 + K_w (alpha^c + alpha^r))
    alpha_r = rv.rail_receptance(TRACK, F_BOGIE)
    limit = 1e-6 / (1 / HELD.contact_stiffness + alpha_r)
    assert rv.interaction_force(TRACK, HELD, F_BOGIE) == pytest.approx(limit, rel=1e-12)
    both = rv.interaction_force(TRACK, HELD, near)
    np.testing.assert_allclose(both, limit, rtol=3e-5)  # the slope of alpha^r over 1e-7 of f
    assert both.mean() == pytest.approx(limit, rel=1e-8)  # which cancels in the mean: the limit is in between


# an undamped track without a mass layer, exactly at k_f = m_r w^2: a two-mass (here one-mass) natural frequency
CUT_RAIL = Rail("m_r = 64 kg/m", 2.1e11, 8192.0, 2.0**-7, 3.217e-5)
CUT_ON = Track(CUT_RAIL, Layer(2.0**27), 0.0, Layer(2.0**27))  # k_f = 2^26 N/m^2 exactly
F_CUT = exact_frequency(lambda f: 64.0 * (2 * np.pi * f) ** 2 == 2.0**26, np.sqrt(2.0**20) / (2 * np.pi))


def test_item5_an_undamped_natural_frequency_where_the_rail_is_unbounded():
    assert CUT_RAIL.mass_per_length == 64.0
    for fn in (rv.rail_receptance, rv.force_ratios, rv.force_transmissibility):
        with pytest.raises(ValueError, match="two natural frequencies.*wavenumber 0.*unbounded"):
            fn(CUT_ON, [10.0, F_CUT])
    with pytest.raises(ValueError, match="two natural frequencies"):
        rv.transmitted_force(CUT_ON, PAPER_WHEEL, F_CUT)
    # the contact force tends to R / alpha_r -> 0 there: it is 0, and small next to it
    assert rv.interaction_force(CUT_ON, PAPER_WHEEL, F_CUT) == 0
    near = np.abs(rv.interaction_force(CUT_ON, PAPER_WHEEL, F_CUT * np.array([1 - 1e-9, 1 + 1e-9])))
    assert np.all(near < 1e-4 * abs(rv.interaction_force(CUT_ON, PAPER_WHEEL, 1.2 * F_CUT)))


# --------------------------------------------------------------------------- item 6: read-only presets
def test_item6_presets_are_read_only():
    for table, key, field in ((rv.SUPPORTS, "booted_sleeper", "mass"), (rv.FASTENERS, "rail_pad", "pad")):
        with pytest.raises(TypeError):
            table[key][field] = 3.0
        with pytest.raises(TypeError):
            table[key] = {field: 3.0}
        with pytest.raises(TypeError):
            del table[key]
    t = paper_track("booted_sleeper", "rail_pad")
    assert (t.mass, t.bearing.stiffness, t.pad.stiffness) == (300.0, 25e6, 100e6)  # the paper's Sect. 3
    # reading works as before
    assert sorted(rv.SUPPORTS) == ["booted_sleeper", "floating_slab"]
    assert dict(rv.FASTENERS["super_elastic"]) == {"pad": 20e6, "label": "super-elastic fastener"}


# --------------------------------------------------------------------------- items 7 and 8: wrong types
BAD_F = {
    "text": "100", "bool": True, "numpy bool": np.True_, "date": np.datetime64("2020-01-01"), "None": None,
    "masked": np.ma.masked_array([10.0, 20.0], mask=[False, True]), "complex array": np.array([10.0 + 1j]),
    "complex scalar": 10.0 + 1j, "2-D": np.ones((2, 2)),
}
BAD_Z = {"text": "1", "bool": True, "complex scalar": 1j, "None": None,
         "masked": np.ma.masked_array([0.0, 1.0], mask=[False, True]), "complex array": np.array([1j])}

F_ENTRY_POINTS = {
    "rail_receptance": lambda f: rv.rail_receptance(TRACK, f),
    "rail_receptance timoshenko": lambda f: rv.rail_receptance(TRACK, f, beam="timoshenko"),
    "mass_receptance": lambda f: rv.mass_receptance(TRACK, f),
    "force_transmissibility_density": lambda f: rv.force_transmissibility_density(TRACK, f, 0.0),
    **{name: fn for name, fn in WITHOUT_Z.items()},
}
Z_ENTRY_POINTS = {name: (lambda fn: lambda z: fn(80.0, z))(fn) for name, fn in WITH_Z.items()}


@pytest.mark.parametrize("bad", list(BAD_F.values()), ids=list(BAD_F))
@pytest.mark.parametrize("fn", list(F_ENTRY_POINTS), ids=list(F_ENTRY_POINTS))
def test_items7_8_wrong_types_for_f_are_refused(fn, bad):
    with pytest.raises(ValueError, match="frequency f") as e:
        F_ENTRY_POINTS[fn](bad)
    assert "nan Hz" not in str(e.value)


@pytest.mark.parametrize("bad", list(BAD_Z.values()), ids=list(BAD_Z))
@pytest.mark.parametrize("fn", list(Z_ENTRY_POINTS), ids=list(Z_ENTRY_POINTS))
def test_items7_8_wrong_types_for_z_are_refused(fn, bad):
    with pytest.raises(ValueError, match="position z"):
        Z_ENTRY_POINTS[fn](bad)


@pytest.mark.parametrize("value", [100, np.int64(100), np.int32(100), np.uint16(100), np.float32(100.0),
                                   np.array(100, dtype=np.int8), [100]], ids=repr)
@pytest.mark.parametrize("fn", list(F_ENTRY_POINTS), ids=list(F_ENTRY_POINTS))
def test_item7_every_real_number_type_is_a_frequency(fn, value):
    np.testing.assert_allclose(F_ENTRY_POINTS[fn](value), F_ENTRY_POINTS[fn](100.0), rtol=1e-14)


@pytest.mark.parametrize("value", [1, np.int64(1), np.float32(1.0)], ids=repr)
@pytest.mark.parametrize("fn", list(Z_ENTRY_POINTS), ids=list(Z_ENTRY_POINTS))
def test_item7_every_real_number_type_is_a_position(fn, value):
    np.testing.assert_allclose(Z_ENTRY_POINTS[fn](value), Z_ENTRY_POINTS[fn](1.0), rtol=1e-14)


def test_item7_a_fraction_is_a_number_too():
    assert rv.rail_receptance(TRACK, Fraction(100), Fraction(1, 2)) == rv.rail_receptance(TRACK, 100.0, 0.5)
    assert rv.force_transmissibility(TRACK, Fraction(100)) == rv.force_transmissibility(TRACK, 100.0)


RAIL_ARGS = dict(name="r", youngs_modulus=2.1e11, density=7850.0, area=7.745e-3, second_moment=3.217e-5)


@pytest.mark.parametrize("build,name", [
    (lambda v: Rail(**{**RAIL_ARGS, "area": v}), "area"),
    (lambda v: Rail(**RAIL_ARGS, shear_coefficient=v), "shear_coefficient"),
    (lambda v: Rail(**RAIL_ARGS, loss_factor=v), "loss_factor"),
    (lambda v: Layer(v), "stiffness"),
    (lambda v: Layer(1e8, loss_factor=v), "loss_factor"),
    (lambda v: Layer(1e8, viscous_damping=v), "viscous_damping"),
    (lambda v: Track(CHN60, Layer(1e8), v, Layer(25e6)), "mass"),
    (lambda v: Wheel(v), "mass"),
    (lambda v: Wheel(700.0, bogie_mass=v), "bogie_mass"),
    (lambda v: Wheel(700.0, contact_stiffness=v), "contact_stiffness"),
])
def test_item7_dataclass_fields_refuse_bool_accept_numpy_ints(build, name):
    for bad in (True, np.True_, "1", None, 1 + 0j):
        with pytest.raises(ValueError, match=name):
            build(bad)
    for good in (np.int64(1), np.int32(1), 1, Fraction(1), np.float32(1.0)):
        built = build(good)
        assert built is not None
    assert isinstance(getattr(build(np.int64(1)), name), float)


def test_item7_labels_must_be_text_and_roughness_plain_numbers():
    with pytest.raises(ValueError, match="label"):
        Layer(1e8, label=3)
    with pytest.raises(ValueError, match="name"):
        Track(CHN60, Layer(1e8), 300.0, Layer(25e6), name=None)
    with pytest.raises(ValueError, match="roughness.*masked"):
        rv.interaction_force(TRACK, PAPER_WHEEL, [10.0, 20.0], np.ma.masked_array([1e-6, 2e-6], mask=[0, 1]))
    with pytest.raises(ValueError, match="roughness = True"):
        rv.interaction_force(TRACK, PAPER_WHEEL, 10.0, True)


@pytest.mark.parametrize("args,name", [((["x"],), "support"), (("booted_sleeper", {"a": 1}), "fastener"),
                                       ((3,), "support"), ((None,), "support"), (("booted_sleeper", 1.5), "fastener")])
def test_item8_paper_track_refuses_non_text_names_with_a_value_error(args, name):
    with pytest.raises(ValueError, match=f"{name} must be one of"):
        paper_track(*args)


# --------------------------------------------------------------------------- item 9: messages
NO_BEARING = Track(CHN60, Layer(1e8, 0.25), 300.0, Layer(0.0, 0.25))
NO_PAD = Track(CHN60, Layer(0.0, 0.25), 300.0, Layer(25e6, 0.25))


@pytest.mark.parametrize("track,layer", [(NO_BEARING, "bearing stiffness k_b"), (NO_PAD, "pad stiffness k_p")])
@pytest.mark.parametrize("fn", [
    lambda t: rv.rail_receptance(t, [0.0, 10.0]),
    lambda t: rv.rail_receptance(t, 0.0, beam="timoshenko"),
    lambda t: rv.mass_receptance(t, 0.0, [0.0, 1.0]),
    lambda t: rv.force_transmissibility_density(t, 0.0, 0.0),
    lambda t: rv.force_ratios(t, 0.0),
    lambda t: rv.force_transmissibility(t, [0.0, 10.0]),
    lambda t: rv.pad_force_transmissibility(t, 0.0),
    lambda t: rv.interaction_force(t, PAPER_WHEEL, 0.0),
    lambda t: rv.transmitted_force(t, PAPER_WHEEL, [0.0, 10.0]),
])
def test_item9_no_static_support_is_said_so(fn, track, layer):
    with pytest.raises(ValueError, match=f"f = 0.0 Hz: the track has no static support.*{layer} is 0.*infinite") as e:
        fn(track)
    assert "damping" not in str(e.value)


def test_item9_no_static_support_is_only_a_static_problem():
    """Above 0 Hz a track without a bearing is a rail on a pad on a free mass: finite, and F_b = 0."""
    w2 = (2 * np.pi * 10.0) ** 2
    kp, m_r = 1e8 * (1 + 0.25j), CHN60.mass_per_length
    kf = kp * (-300.0 * w2) / (kp - 300.0 * w2)  # Eq. (4) with k_b = 0
    assert abs(rv.rail_receptance(NO_BEARING, 10.0)) == pytest.approx(
        np.sqrt(2) / (4 * CHN60.bending_stiffness**0.25 * abs(m_r * w2 - kf) ** 0.75), rel=1e-12)
    assert rv.force_transmissibility(NO_BEARING, 10.0) == 0


ABSURD_INPUTS = [
    (Track(CHN60, Layer(1e8, 1e300), 300.0, Layer(25e6, 0.25)), 10.0, r"pad's loss_factor = 1e\+300 is out of range"),
    (Track(CHN60, Layer(1e8, 0.25), 300.0, Layer(25e6, 1e300)), 0.0, r"bearing's loss_factor = 1e\+300 is out of range"),
    (TRACK, 1e150, r"the frequency f = 1e\+150 Hz is out of range"),
    (TRACK, 1e80, r"the frequency f = 1e\+80 Hz is out of range"),
    (Track(CHN60, Layer(1e8, 0.25), 1e300, Layer(25e6, 0.25)), 100.0, r"rho_l = 1e\+300 kg/m is out of range"),
    (Track(CHN60, Layer(1e300, 0.25), 300.0, Layer(25e6, 0.25)), 10.0, r"pad stiffness = 1e\+300 N/m\^2 is out"),
    (Track(CHN60, Layer(1e8, 0.25, 1e300), 300.0, Layer(25e6)), 10.0, r"pad's viscous_damping = 1e\+300 N s/m\^2"),
]
ABSURD_RATIOS = [  # bounded ratios: at an absurd frequency alone they give their limit (issue 24)
    lambda t, f: rv.force_transmissibility(t, f),
    lambda t, f: rv.pad_force_transmissibility(t, [f]),
]
ABSURD_FNS = [
    lambda t, f: rv.rail_receptance(t, f),
    lambda t, f: rv.rail_receptance(t, [f], [0.0, 1.0], beam="timoshenko"),
    lambda t, f: rv.mass_receptance(t, f),
    lambda t, f: rv.force_transmissibility_density(t, f, 1.0),
    lambda t, f: rv.foundation_stiffness(t, f),
    lambda t, f: rv.wavenumbers(t, f),
    *ABSURD_RATIOS,
    lambda t, f: rv.interaction_force(t, PAPER_WHEEL, f),
    lambda t, f: rv.transmitted_force(t, PAPER_WHEEL, f),
]


@pytest.mark.parametrize("fn,track,f,match", [
    (fn, *case) for case in ABSURD_INPUTS for fn in ABSURD_FNS
    if not (fn in ABSURD_RATIOS and case[2].startswith("the frequency"))
])
def test_items9_13_absurd_inputs_name_the_input_without_warnings(fn, track, f, match):
    with pytest.raises(ValueError, match=match) as e:
        fn(track, f)  # the fixture turns any RuntimeWarning into a failure
    assert "damping there" not in str(e.value) and "np." not in str(e.value)


def test_items9_13_a_huge_mass_is_harmless_statically():
    heavy = Track(CHN60, Layer(1e8, 0.25), 1e300, Layer(25e6, 0.25))
    assert rv.force_transmissibility(heavy, 0.0) == pytest.approx(1.0, abs=1e-12)  # the static answer
    assert rv.rail_receptance(heavy, 0.0) == rv.rail_receptance(TRACK, 0.0)


@pytest.mark.parametrize("wheel,f,match", [
    (PAPER_WHEEL, 1e150, r"the frequency f = 1e\+150 Hz is out of range"),
    (Wheel(1e300), 10.0, r"mass M_w = 1e\+300 kg is out of range"),
    (Wheel(700.0, suspension_stiffness=1e300), 10.0, r"suspension_stiffness = 1e\+300 N/m is out of range"),
    (Wheel(700.0, contact_stiffness=1e300), 10.0, r"contact_stiffness = 1e\+300 N/m is out of range"),
])
@pytest.mark.parametrize("fn", [
    lambda w, f: rv.wheel_receptance(w, f),
    lambda w, f: rv.wheel_dynamic_stiffness(w, [f]),
    lambda w, f: rv.interaction_force(TRACK, w, f),
    lambda w, f: rv.transmitted_force(TRACK, w, [f]),
])
def test_items9_13_absurd_wheels_name_the_input_without_warnings(fn, wheel, f, match):
    with pytest.raises(ValueError, match=match):
        fn(wheel, f)


def test_items9_13_the_wheel_at_an_absurdly_small_frequency():
    # alpha^w ~ -1/((M_w + M_B) w^2) = -1/(1500 (2 pi 1e-160)^2) ~ -1e315 m/N: too large for a float
    decades = -math.log10(1500.0 * (2 * math.pi * 1e-160) ** 2)
    assert decades > 308
    with pytest.raises(ValueError, match=rf"f = 1e-160 Hz: the wheel receptance .* = -1e{decades:.0f} m/N, too large") as e:
        rv.wheel_receptance(PAPER_WHEEL, [1e-160])
    assert "damping" not in str(e.value)
    # the stiffness, the contact force and the transmitted force tend to 0 there: no warning, and tiny
    assert abs(rv.wheel_dynamic_stiffness(PAPER_WHEEL, 1e-160)) < 1e-300
    assert abs(rv.interaction_force(TRACK, PAPER_WHEEL, 1e-160)) < 1e-300
    assert rv.transmitted_force(TRACK, PAPER_WHEEL, [1e-160])[0] < 1e-300


def test_item9_values_are_shown_in_plain_numbers():
    active = Layer.from_function(lambda f: 1e7 - 1e6j * f)
    with pytest.raises(ValueError, match=r"at f = 10.0 Hz it gives \(10000000-10000000j\)") as e:
        rv.rail_receptance(Track(CHN60, active, 300.0, Layer(25e6)), np.array([0.0, 10.0]))
    assert "np." not in str(e.value)
    with pytest.raises(ValueError, match=r"got pad = 100000000.0\.") as e:
        Track(CHN60, np.float64(1e8), 300.0, Layer(25e6))
    with pytest.raises(ValueError, match=r"got track = 1.0\.") as e:
        rv.force_transmissibility(np.float64(1.0), 10.0)
    with pytest.raises(ValueError, match=r"roughness = \[nan\]"):
        rv.interaction_force(TRACK, PAPER_WHEEL, [10.0], np.array([np.nan]))


def test_item13_ordinary_and_singular_inputs_raise_no_runtime_warning():
    """The paper's tracks over the audio range, and the undamped singular points, with warnings as errors."""
    f = np.linspace(0.0, 5000.0, 2001)
    for s in ("booted_sleeper", "floating_slab"):
        for p in ("rail_pad", "super_elastic"):
            t = paper_track(s, p)
            rv.rail_receptance(t, f, [0.0, 1.0])
            rv.rail_receptance(t, f[1:], beam="timoshenko")
            rv.force_transmissibility_density(t, f, [0.0, 1.0])
            rv.transmitted_force(t, PAPER_WHEEL, f)
    rv.rail_receptance(UNDAMPED, [0.0, F_BLOCKED, 1e4], [0.0, 3.0])
    rv.transmitted_force(UNDAMPED, PAPER_WHEEL, [0.0, F_BLOCKED])
    rv.interaction_force(CUT_ON, PAPER_WHEEL, [0.0, F_CUT])
    rv.interaction_force(TRACK, HELD, [0.0, F_BOGIE])


@pytest.mark.parametrize("layer,f,match", [
    (Layer(1e8, 0.25, 1e4), 1e305, r"overflows at f = 1e\+305 Hz \(k = 100000000.0 N/m\^2, eta = 0.25, c = 10000.0"),
    (Layer(1e10, 1e300), 1.0, r"overflows at f = 0.5 Hz \(k = 10000000000.0 N/m\^2, eta = 1e\+300"),
])
def test_items9_13_a_layer_that_overflows_says_so_without_warnings(layer, f, match):
    with pytest.raises(ValueError, match=match):
        layer.dynamic_stiffness([0.5, f])


@pytest.mark.parametrize("value, shown", [(np.datetime64("2020-01-01"), "2020-01-01"), (10 + 1j, "(10+1j)"),
                                          (np.array([10 + 1j]), "[(10+1j)]")])
def test_messages_show_dates_and_complex_numbers_plainly(value, shown):
    with pytest.raises(ValueError) as e:
        rv.rail_receptance(TRACK, value)
    assert shown in str(e.value) and "np." not in str(e.value), str(e.value)
