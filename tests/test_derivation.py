"""The sympy chain (railvib_lib.derivation) against the hand-written library and independent routes."""

import dataclasses

import numpy as np
import pytest
import sympy as sp
from scipy import integrate

import railvib_lib as rv
from railvib_lib import derivation as d
from railvib_lib.symbols import A_r, E_r, F, I_r, X_r, k_b, k_f, k_p, omega, rho_l, rho_r, z

PAPER = [(s, fa) for s in rv.SUPPORTS for fa in rv.FASTENERS]
F_GRID = np.linspace(0.0, 2000.0, 2001)


@pytest.fixture(scope="module")
def c():
    return d.chain()


@pytest.mark.parametrize("support,fastener", PAPER)
@pytest.mark.parametrize("name", d.NAMES)
def test_evaluate_equals_library_on_paper_tracks(name, support, fastener):
    track = rv.paper_track(support, fastener)
    f = F_GRID[1:] if name == "interaction_force" else F_GRID
    lib = {
        "rail_receptance": lambda: rv.rail_receptance(track, f),
        "mass_receptance": lambda: rv.mass_receptance(track, f),
        "pad_force": lambda: rv.force_ratios(track, f)[0],
        "bearing_force": lambda: rv.force_ratios(track, f)[1],
        "interaction_force": lambda: rv.interaction_force(track, rv.PAPER_WHEEL, f),
    }[name]()
    got = d.evaluate(name, track, f, wheel=rv.PAPER_WHEEL)
    assert got.shape == f.shape and np.iscomplexobj(got)
    np.testing.assert_allclose(got, lib, rtol=1e-11, atol=0)


def random_tracks(n=25, seed=1):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        eta = rng.uniform(0.01, 0.5)
        rail = rv.Rail("random", rng.uniform(1.5e11, 2.3e11), rng.uniform(7000, 8000),
                       rng.uniform(5e-3, 9e-3), rng.uniform(1.5e-5, 4e-5))
        yield rv.Track(rail, rv.Layer(rng.uniform(5e6, 500e6), eta), rng.uniform(100, 3000),
                       rv.Layer(rng.uniform(2e6, 100e6), rng.uniform(0.01, 0.5)))


@pytest.mark.parametrize("track", list(random_tracks()), ids=lambda t: f"kp{t.pad.stiffness:.3g}")
def test_evaluate_equals_library_on_random_tracks(track):
    f = np.linspace(0.5, 3000.0, 900)
    wheel = rv.Wheel(600.0 + track.mass / 10)
    np.testing.assert_allclose(d.evaluate("rail_receptance", track, f), rv.rail_receptance(track, f),
                               rtol=1e-10)
    np.testing.assert_allclose(d.evaluate("mass_receptance", track, f), rv.mass_receptance(track, f),
                               rtol=1e-10)
    pad, bearing = rv.force_ratios(track, f)
    np.testing.assert_allclose(d.evaluate("bearing_force", track, f), bearing, rtol=1e-10)
    np.testing.assert_allclose(d.evaluate("pad_force", track, f), pad, rtol=1e-10)
    np.testing.assert_allclose(d.evaluate("interaction_force", track, f, wheel),
                               rv.interaction_force(track, wheel, f), rtol=1e-10)


def undamped():
    return rv.Track(rv.CHN60, rv.Layer(100e6), 300.0, rv.Layer(25e6))


def test_undamped_track_follows_the_radiation_rule():
    track = undamped()
    # avoid the two singular frequencies of k_f (zero and pole) and the cut-on points
    f = np.array([0.0, 5.0, 20.0, 40.0, 60.0, 80.0, 150.0, 200.0, 300.0, 600.0, 1500.0])
    got = d.evaluate("rail_receptance", track, f)
    np.testing.assert_allclose(got, rv.rail_receptance(track, f), rtol=1e-10)
    # static: the Winkler beam, real and positive (the old principal-root choice gave +2.3e-8 i)
    ks = 100e6 * 25e6 / 125e6
    beta = (ks / (4 * rv.CHN60.bending_stiffness)) ** 0.25
    assert got[0].real == pytest.approx(beta / (2 * ks), rel=1e-12)
    assert abs(got[0].imag) < 1e-12 * abs(got[0])
    # nothing grows along the rail: |X(5 m)| <= |X(0)| at every frequency (independent of evaluate's roots:
    # the library's roots at 5 m, and the chain's kept roots have Re k <= 0)
    kk1, kk2 = d.chain().root_choice.of_lambda
    fk = [sp.lambdify(d.lam, e, "numpy") for e in (kk1, kk2)]
    lam = (track.rail.mass_per_length * (2 * np.pi * f) ** 2 - rv.foundation_stiffness(track, f)) / \
        track.rail.bending_stiffness
    lam = lam + 0j
    for g in fk:
        assert np.all(g(lam).real <= 1e-15)
    # an undamped track radiates energy: Im X(0) < 0 where a wave propagates (50-100 Hz and above 225 Hz)
    assert np.all(got[[4, 5, 8, 9, 10]].imag < 0)


def test_root_choice_is_proved(c):
    assert all(c.root_choice.proof.values()), c.root_choice.proof
    assert len(c.root_choice.proof) >= 7


def test_eq6_comes_from_the_distributional_residual(c):
    # the delta'' term is the slope condition, the delta term the shear jump (with the load)
    res = c.bc.residual
    assert set(res) == {sp.DiracDelta(z, 2), sp.DiracDelta(z)}
    # the printed Eq. (6) at 0+ has the opposite sign of the derived condition
    derived = c.eq6[1]
    printed = d.PRINTED[6][1]
    assert sp.simplify(derived.lhs + printed.lhs.subs(X_r.diff(z, 3).subs(z, 0),
                                                       sp.Symbol("X_{r}'''(0^{+})"))) == 0


def test_eq10_and_printed_eq10(c):
    for got, printed in zip(c.eq10, d.PRINTED[10]):
        assert sp.simplify(got.rhs - printed.rhs) == 0
    # and the printed Eq. (6), applied to Eq. (9), would give -Eq. (10)
    right = c.bc.right
    wrong = [sp.Eq(right.diff(z).subs(z, 0), 0), sp.Eq(-E_r * I_r * right.diff(z, 3).subs(z, 0), F / 2)]
    sol = sp.solve(wrong, [d.C1, d.C2], dict=True)[0]
    for printed in d.PRINTED[10]:
        assert sp.simplify(sol[printed.lhs] + printed.rhs) == 0


def test_chain_matches_the_printed_equations(c):
    for n, got in ((1, c.eq1), (2, c.eq2), (3, c.eq3), (4, c.eq4), (5, c.eq5), (8, c.eq8),
                   (11, c.eq11), (14, c.eq14), (15, c.eq15), (16, c.eq16), (17, c.eq17)):
        printed = d.PRINTED_READ[n]
        assert sp.simplify((got.lhs - got.rhs) - (printed.lhs - printed.rhs)) == 0, n


def test_printed_eq2_has_an_ordinary_derivative_that_must_be_read_as_partial(c):
    # as typeset, d^2/dt^2 acts on x_s(t): that is not the derived Eq. (2) ...
    printed, read = d.PRINTED[2], d.PRINTED_READ[2]
    assert sp.simplify((c.eq2.lhs - c.eq2.rhs) - (printed.lhs - printed.rhs)) != 0
    assert printed.lhs.atoms(sp.Derivative) == {d.x_s_of_t.diff(d.t, 2)}
    # ... read as the partial derivative of x_s(z, t), it is; the other equations are unchanged
    assert read.lhs.atoms(sp.Derivative) == {d.x_s.diff(d.t, 2)}
    assert all(d.PRINTED_READ[n] == d.PRINTED[n] for n in d.PRINTED if n != 2)


def test_the_chain_read_from_the_disk_cache_is_the_chain_derived_afresh(tmp_path, monkeypatch):
    import pickle

    monkeypatch.setenv("RAILVIB_CACHE_DIR", str(tmp_path))
    path = d._cache_file()
    assert path.parent == tmp_path and not path.exists()
    fresh = d.chain(cache=False)
    assert not path.exists()  # cache=False neither reads nor writes
    path.write_bytes(pickle.dumps(fresh))
    back = pickle.loads(path.read_bytes())
    for name in ("eq1", "eq2", "eq3", "eq4", "eq5", "eq8", "eq9", "eq11", "eq14", "eq15", "eq17"):
        assert getattr(back, name) == getattr(fresh, name), name
    assert back.eq12.bearing == fresh.eq12.bearing and back.root_choice.proof == fresh.root_choice.proof
    assert all(v for v in back.root_choice.proof.values())
    # the key follows the source: another sympy, Python or derivation gives another file
    monkeypatch.setattr(d, "_CACHE_VERSION", d._CACHE_VERSION + 1)
    assert d._cache_file() != path
    monkeypatch.setenv("RAILVIB_CACHE_DIR", "")
    assert d._cache_file() is None


def test_eq14_from_the_free_body_differs_from_a_wrong_sign():
    # the free-body route would catch a sign slip: flipping the roughness sign breaks the equality
    got = d.eq14()
    wrong = sp.Eq(d.M_w * d.x_w.diff(d.t, 2), -d.k_H * (d.x_w - d.x_rc - d.r))
    assert sp.simplify(got.rhs - wrong.rhs) != 0
    assert sp.simplify(got.rhs - d.PRINTED[14].rhs) == 0


def test_eq12_closed_form_against_quadrature():
    """Independent route: integrate k_b X_s(z) over z numerically (library X_s), compare with Eq. (12).

    Composite 10-point Gauss-Legendre quadrature out to 40 of each frequency's slowest decay
    lengths (the rest is below e^-40), on panels of at most an eighth of the shortest wavelength
    and a tenth of a decay length; the same on twice as many panels agrees."""
    f = np.array([5.0, 30.0, 46.0, 80.0, 150.0, 225.0, 400.0])
    nodes, weights = np.polynomial.legendre.leggauss(10)
    for support, fastener in PAPER:
        track = rv.paper_track(support, fastener)
        got = d.evaluate("bearing_force", track, f)
        kb = track.bearing.dynamic_stiffness(f)
        k1v, k2v = rv.wavenumbers(track, f)
        for fi, kbi, k1i, k2i, gi in zip(f, kb, k1v, k2v, got):
            length = 40.0 / min(-k1i.real, -k2i.real)
            wavelength = 2 * np.pi / max(abs(k1i.imag), abs(k2i.imag))
            n = int(np.ceil(max(length / (wavelength / 8), 400)))
            results = []
            for panels in (n, 2 * n):
                edges = np.linspace(0.0, length, panels + 1)
                half = np.diff(edges)[:, None] / 2
                z = (edges[:-1, None] + half * (1 + nodes)).ravel()
                w = (half * weights).ravel()
                results.append(2 * np.sum(w * kbi * rv.mass_receptance(track, fi, z)))
            assert results[0] == pytest.approx(results[1], rel=1e-9), (support, fastener, fi)
            assert results[0] == pytest.approx(gi, rel=1e-6), (support, fastener, fi)


def test_eq11_lambdified_against_library(c):
    fn = sp.lambdify((omega, k_p, k_b, rho_l), c.eq11.rhs / X_r, "numpy")
    f = np.linspace(0, 800, 401)
    for support, fastener in PAPER:
        tr = rv.paper_track(support, fastener)
        ratio = fn(2 * np.pi * f, tr.pad.dynamic_stiffness(f), tr.bearing.dynamic_stiffness(f), tr.mass)
        zz = np.array([0.0, 1.0, 2.0, 4.0])
        xs = ratio[:, None] * rv.rail_receptance(tr, f, zz)
        np.testing.assert_allclose(xs, rv.mass_receptance(tr, f, zz), rtol=1e-12)
        dens = np.abs(tr.bearing.dynamic_stiffness(f)[:, None] * xs)
        np.testing.assert_allclose(dens, rv.force_transmissibility_density(tr, f, zz), rtol=1e-12)


def test_ei_drops_out_of_eq12(c):
    assert not c.eq12.bearing.has(E_r) and not c.eq12.bearing.has(I_r)
    assert sp.simplify(c.eq12.rail_integral_lambda - 1 / (k_f - rho_r * A_r * omega**2)) == 0


def _pad_peak(track):
    f = np.linspace(20.0, 400.0, 38001)
    return f[np.argmax(rv.pad_force_transmissibility(track, f))]


@pytest.mark.parametrize("support,fastener", PAPER)
def test_two_mass_upper_frequency_is_the_pad_peak(c, support, fastener):
    track = rv.paper_track(support, fastener)
    upper = sp.lambdify((k_p, k_b, rho_l, c.two_mass.m_r), c.two_mass.upper)
    f2 = upper(track.pad.stiffness, track.bearing.stiffness, track.mass, track.rail.mass_per_length) / (2 * np.pi)
    peak = _pad_peak(track)
    single = np.sqrt(track.pad.stiffness / track.rail.mass_per_length) / (2 * np.pi)
    assert f2 == pytest.approx(peak, rel=5e-3)
    assert single < 0.975 * peak  # the single-mass estimate is low on every paper track
    # the same from det(K - omega^2 M), numerically, with numpy's eigenvalues
    K = np.array([[track.pad.stiffness, -track.pad.stiffness],
                  [-track.pad.stiffness, track.pad.stiffness + track.bearing.stiffness]])
    M = np.diag([track.rail.mass_per_length, track.mass])
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real)
    assert np.sqrt(w2[1]) / (2 * np.pi) == pytest.approx(f2, rel=1e-12)


@pytest.mark.parametrize("factor", [0.25, 4.0])
def test_pad_peak_does_not_move_with_the_rail_bending_stiffness(factor):
    track = rv.paper_track("booted_sleeper", "rail_pad")
    stiffer = dataclasses.replace(track, rail=dataclasses.replace(track.rail,
                                  youngs_modulus=track.rail.youngs_modulus * factor))
    assert _pad_peak(stiffer) == pytest.approx(_pad_peak(track), abs=0.02)


def test_evaluate_rejects_bad_input():
    track = rv.paper_track()
    with pytest.raises(ValueError, match="name"):
        d.evaluate("receptance", track, 10.0)
    with pytest.raises(ValueError, match="wheel"):
        d.evaluate("interaction_force", track, 10.0)
    with pytest.raises(ValueError, match="frequency"):
        d.evaluate("rail_receptance", track, -1.0)


def test_evaluate_from_eight_threads_at_once_while_its_cache_is_built(monkeypatch):
    """Issue 24, item 4: the lambdified functions' cache was visible before it was complete, so a
    second thread in the first seconds got ``KeyError: 'interaction_force'``. Here lambdify is
    slowed down, so that the other threads surely arrive while the first one builds the cache."""
    import threading
    import time

    import numpy as np

    import railvib_lib as rv
    from railvib_lib import derivation

    lambdify = derivation.sp.lambdify

    def slow(*args, **kwargs):
        time.sleep(0.1)
        return lambdify(*args, **kwargs)

    derivation.chain()              # the chain itself is not what is tested here
    derivation._FUNCS.clear()       # as in a fresh kernel: the first call builds the cache
    monkeypatch.setattr(derivation.sp, "lambdify", slow)
    track, f = rv.paper_track(), np.linspace(0.0, 500.0, 11)
    results, errors = [None] * 8, []

    def work(i):
        try:
            name = "interaction_force" if i % 2 else "rail_receptance"
            results[i] = derivation.evaluate(name, track, f, wheel=rv.PAPER_WHEEL)
        except Exception as err:  # noqa: BLE001 - collected, then reported by the assert
            errors.append(repr(err))

    threads = [threading.Thread(target=work, args=(i,)) for i in range(8)]
    threads[0].start()
    time.sleep(0.25)                # the first thread is inside the build (5 x 0.1 s)
    for t in threads[1:]:
        t.start()
    for t in threads:
        t.join()
    monkeypatch.undo()
    assert not errors, errors
    alone = {n: derivation.evaluate(n, track, f, wheel=rv.PAPER_WHEEL)
             for n in ("rail_receptance", "interaction_force")}
    for i, r in enumerate(results):
        np.testing.assert_array_equal(r, alone["interaction_force" if i % 2 else "rail_receptance"])


def test_chain_returns_a_copy_and_printed_is_read_only():
    """Issue 24, item 5: ``c = chain(); c.point_receptance *= 2`` changed the expected answers for
    the rest of the kernel, and PRINTED was a plain dict anyone could change."""
    import pytest
    import sympy as sp

    from railvib_lib import derivation
    from railvib_lib.exercises import answer_key, check

    c = derivation.chain()
    right = c.point_receptance
    c.point_receptance *= 2
    c.eq12.pad = sp.Integer(0)
    fresh = derivation.chain()
    assert fresh.point_receptance == right and fresh.eq12.pad != 0
    assert not check("02.1", c.point_receptance)      # the doubled one is not accepted
    assert check("02.1", answer_key.solution("02.1"))
    with pytest.raises(TypeError):
        derivation.PRINTED[4] = sp.Integer(0)
    with pytest.raises(TypeError):
        derivation.PRINTED_READ[2] = sp.Integer(0)
