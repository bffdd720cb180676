"""The wheel model and the wheel/rail interaction (Eqs. 14-17) against independent checks."""

import numpy as np
import pytest
import sympy as sp

import railvib_lib as rv
from railvib_lib import PAPER_WHEEL, Wheel, paper_track

F = np.linspace(1.0, 600.0, 59901)


def test_paper_wheel():
    w = PAPER_WHEEL
    assert (w.mass, w.bogie_mass, w.suspension_stiffness, w.suspension_damping, w.contact_stiffness) == (
        700.0, 800.0, 9.35e5, 2.5e5, 1.14e9)
    assert rv.contact_receptance(w) == pytest.approx(1 / 1.14e9)


def test_unsprung_mass_limit():
    f = np.array([1.0, 10.0, 100.0, 1000.0])
    alpha = rv.wheel_receptance(Wheel(700.0), f)
    np.testing.assert_allclose(alpha, -1 / (700.0 * (2 * np.pi * f) ** 2), rtol=1e-13)


def test_free_mass_at_high_frequency():
    """With the suspension, the wheel tends to the unsprung mass; the error ~ c_s/(M_w omega)."""
    f = np.array([500.0, 2000.0, 8000.0])
    w = 2 * np.pi * f
    err = np.abs(rv.wheel_receptance(PAPER_WHEEL, f) * (-700.0 * w**2) - 1)
    bound = 2 * PAPER_WHEEL.suspension_damping / (700.0 * w)
    assert np.all(err < bound) and np.all(np.diff(err) < 0) and err[-1] < 0.01


def test_two_mass_system_solved_by_hand_with_sympy():
    mw, mb, ks, cs, w, force = sp.symbols("M_w M_B k_s c_s omega F", positive=True)
    xw, xb = sp.symbols("x_w x_b")
    spring = ks + sp.I * w * cs
    sol = sp.solve([sp.Eq(-mw * w**2 * xw + spring * (xw - xb), force),
                    sp.Eq(-mb * w**2 * xb + spring * (xb - xw), 0)], [xw, xb])
    alpha = sp.lambdify((w, mw, mb, ks, cs, force), sol[xw] / force, "numpy")
    f = np.array([0.5, 3.0, 7.0, 30.0, 300.0])
    expected = alpha(2 * np.pi * f, 700.0, 800.0, 9.35e5, 2.5e5, 1.0)
    np.testing.assert_allclose(rv.wheel_receptance(PAPER_WHEEL, f), expected, rtol=1e-12)


def test_soft_suspension_decouples_the_bogie():
    f = np.array([2.0, 20.0, 200.0])
    soft = Wheel(700.0, bogie_mass=800.0, suspension_stiffness=1.0, suspension_damping=0.0)
    np.testing.assert_allclose(rv.wheel_receptance(soft, f), rv.wheel_receptance(Wheel(700.0), f), rtol=1e-4)  # error ~ k_s/(M_w w^2)
    # ... while a stiff one makes wheel and bogie one mass at low frequency
    stiff = Wheel(700.0, bogie_mass=800.0, suspension_stiffness=1e12)
    np.testing.assert_allclose(rv.wheel_receptance(stiff, f[:1]), -1 / (1500.0 * (2 * np.pi * f[:1]) ** 2), rtol=1e-6)


def test_wheel_receptance_at_zero_hz_is_refused_but_force_is_zero():
    with pytest.raises(ValueError, match="0 Hz"):
        rv.wheel_receptance(PAPER_WHEEL, [0.0, 10.0])
    assert rv.interaction_force(paper_track(), PAPER_WHEEL, 0.0) == 0


def test_interaction_force_solves_eqs_14_15_directly():
    """Solve wheel, contact spring and rail as one linear system, unknowns X_w, X_r, F, per frequency."""
    track = paper_track("floating_slab", "super_elastic")
    f = np.array([5.0, 40.0, 120.0, 450.0])
    got = rv.interaction_force(track, PAPER_WHEEL, f, roughness=2e-6)
    kw = rv.wheel_dynamic_stiffness(PAPER_WHEEL, f)
    ar = rv.rail_receptance(track, f)
    kh = PAPER_WHEEL.contact_stiffness
    for i in range(len(f)):
        # K_w X_w = -F (wheel), X_r = alpha_r F (rail), F = k_H (X_w - X_r + R) (Eq. 15)
        a = np.array([[kw[i], 0, 1], [0, 1, -ar[i]], [kh, -kh, -1]], dtype=complex)
        x = np.linalg.solve(a, np.array([0, 0, -kh * 2e-6], dtype=complex))
        assert got[i] == pytest.approx(x[2], rel=1e-10)


def test_rigid_limits():
    """A very heavy wheel on a very stiff track: the contact spring takes all, F = k_H R."""
    heavy = Wheel(1e12, contact_stiffness=1.14e9)
    rail = rv.Rail("stiff", 2.1e11 * 1e6, 7850.0, 7.745e-3, 3.217e-5)
    stiff = rv.Track(rail, rv.Layer(1e14, 0.1), 300.0, rv.Layer(1e14, 0.1))
    assert abs(rv.interaction_force(stiff, heavy, 100.0)) == pytest.approx(1.14e9 * 1e-6, rel=1e-3)


def test_roughness_scalar_or_array_and_linear():
    t = paper_track()
    f = np.array([10.0, 100.0])
    one = rv.interaction_force(t, PAPER_WHEEL, f, 1e-6)
    np.testing.assert_allclose(rv.interaction_force(t, PAPER_WHEEL, f, np.array([1e-6, 3e-6])), one * [1, 3])
    np.testing.assert_allclose(rv.transmitted_force(t, PAPER_WHEEL, f), np.abs(one) * rv.force_transmissibility(t, f))
    with pytest.raises(ValueError, match="roughness"):
        rv.interaction_force(t, PAPER_WHEEL, f, np.array([1e-6, 1e-6, 1e-6]))


@pytest.mark.parametrize("kwargs,name", [(dict(mass=0.0), "mass"), (dict(mass=700.0, bogie_mass=-1.0), "bogie_mass"),
                                         (dict(mass=700.0, suspension_damping=float("nan")), "suspension_damping"),
                                         (dict(mass=700.0, contact_stiffness=0.0), "contact_stiffness")])
def test_bad_wheel(kwargs, name):
    with pytest.raises(ValueError, match=name):
        Wheel(**kwargs)


# --------------------------------------------------------------------------- the paper's claims (Sect. 4)
def bands(mask):
    """(start, end) frequencies of the runs where mask is True."""
    edges = np.flatnonzero(np.diff(np.r_[0, mask.astype(int), 0]))
    return [(F[a], F[b - 1]) for a, b in zip(edges[::2], edges[1::2])]


@pytest.mark.parametrize("support,lo,hi", [("booted_sleeper", 80, 180), ("floating_slab", 50, 160)])
def test_soft_fastener_lowers_interaction_force_in_the_medium_band(support, lo, hi):
    fi = {p: np.abs(rv.interaction_force(paper_track(support, p), PAPER_WHEEL, F)) for p in rv.FASTENERS}
    lower = bands(fi["super_elastic"] < fi["rail_pad"])
    main = max(lower, key=lambda b: b[1] - b[0])
    assert abs(main[0] - lo) < 0.2 * lo and abs(main[1] - hi) < 0.1 * hi  # "about 80-180 Hz" / "50-160 Hz"
    band = (F >= lo) & (F <= hi)
    assert np.all(fi["super_elastic"][band] < fi["rail_pad"][band])
    # "magnificently reduced": more than 10 dB somewhere in the band
    assert np.max(20 * np.log10(fi["rail_pad"][band] / fi["super_elastic"][band])) > 10


@pytest.mark.parametrize("support,start", [("booted_sleeper", 80), ("floating_slab", 50)])
def test_transmitted_force_lower_from_80_and_50_hz_but_higher_at_some_low_frequencies(support, start):
    fb = {p: rv.transmitted_force(paper_track(support, p), PAPER_WHEEL, F) for p in rv.FASTENERS}
    lower = fb["super_elastic"] < fb["rail_pad"]
    last_higher = F[np.flatnonzero(~lower)[-1]]
    assert abs(last_higher - start) < 0.1 * start  # lower everywhere above ~80 / ~50 Hz
    assert np.all(lower[F > 1.1 * start])
    assert np.any(~lower[F < start])  # "a bit larger at certain low frequencies"
