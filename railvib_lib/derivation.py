"""The paper's derivation, Eqs. (1)-(17), as one sympy chain.

Each step is a small function named after the equation it produces. It takes
the previous step's sympy objects and returns new ones, so that nothing is
typed twice: the lectures call these steps, display their results as
equations, and go on from them; the lectures' companions (``notebooks/checks/``)
check each step against an independent route.

The only things typed by hand are the physics a student writes down first:

* the energies of the track (:func:`lagrangian`), from which Eqs. (1)-(2)
  follow by Hamilton's principle;
* the free-body diagram of the wheel on its contact spring (:func:`eq14`);
* the equations *as printed in the paper* (:data:`PRINTED`), typed once, so
  that each derived step can be compared with what the paper shows and the
  misprints are exposed rather than hidden.

:func:`evaluate` lambdifies the chain's final expressions into numpy functions
of frequency, independent of the hand-written closed forms in
:mod:`railvib_lib.track` and :mod:`railvib_lib.wheel` (the tests compare them).

Conventions as in the rest of the library: e^{i omega t}, downward positive,
per rail. The rail's E_r = 2.1e11 Pa and rho_r = 7850 kg/m^3 are assumed (the
paper does not give them).
"""

from __future__ import annotations

from math import comb
import threading
from types import MappingProxyType, SimpleNamespace

import numpy as np
import sympy as sp
from sympy.calculus.util import function_range

from .symbols import (
    A_r, C1, C2, E_r, F, I_r, X_r, X_s, k, k1, k2, k_b, k_f, k_p, omega, rho_l, rho_r, t, x_r, x_s, z,
)

__all__ = [
    "PRINTED", "PRINTED_READ", "x_s_of_t", "localise",
    "lagrangian", "eq1_eq2", "harmonic", "eq11", "eq3_eq4", "eq5_eq6", "eq7_eq8",
    "root_choice", "eq9", "eq10", "point_receptance", "eq12", "eq13", "two_mass_frequencies",
    "eq14", "eq15", "wheel_receptance", "eq16", "eq17", "chain", "evaluate", "NAMES",
    "lam", "M_w", "M_B", "k_ps", "c_ps", "k_H", "x_w", "x_rc", "r", "X_w", "X_rc", "R",
    "alpha_w", "alpha_r",
    "alpha_c", "F_b", "F_pad", "T_F", "slope_0", "shear_0",
]

# symbols of the later steps (the track's symbols are in railvib_lib.symbols)
lam = sp.Symbol("lambda")                          # k^4 of Eq. (8)
M_w = sp.Symbol("M_w", positive=True)              # wheel (unsprung) mass, kg
M_B = sp.Symbol("M_B", nonnegative=True)           # bogie share above the primary suspension, kg
k_ps = sp.Symbol("k_ps", nonnegative=True)         # primary suspension stiffness, N/m
c_ps = sp.Symbol("c_ps", nonnegative=True)         # primary suspension damping, N s/m
k_H = sp.Symbol("k_H", positive=True)              # linearised contact stiffness, N/m
x_w = sp.Function("x_w")(t)                        # wheel displacement, downward positive
x_rc = sp.Function("x_r")(t)                       # rail displacement at the contact point
r = sp.Function("r")(t)                            # roughness: + asperity, - dip
X_w, X_rc, R = sp.symbols("X_w X_r R")             # their complex amplitudes
alpha_w, alpha_r, alpha_c = sp.symbols("alpha^w alpha^r alpha^c")
F_b, F_pad, T_F = sp.Symbol("F_b"), sp.Symbol("F_pad"), sp.Symbol("T_F")

_E = sp.exp(sp.I * omega * t)
# the slope X_r'(0+) and the third derivative X_r'''(0+) just right of the load (Eq. 6)
slope_0 = sp.Symbol("X_{r}'(0^{+})")
shear_0 = sp.Symbol("X_{r}'''(0^{+})")

# the paper's Eq. (2) writes d^2 x_s/dt^2: an ordinary derivative, of a function of t alone
x_s_of_t = sp.Function("x_s")(t)

#: The equations as printed in the paper, typed once, misprints included.
PRINTED = {
    1: sp.Eq(rho_r * A_r * x_r.diff(t, 2) + E_r * I_r * x_r.diff(z, 4) + k_p * (x_r - x_s),
             F * _E * sp.DiracDelta(z)),
    # printed with an ordinary d^2/dt^2 of x_s (as if x_s depended on t alone); see PRINTED_READ
    2: sp.Eq(rho_l * x_s_of_t.diff(t, 2) + (k_p + k_b) * x_s - k_p * x_r, 0),
    3: sp.Eq(-rho_r * A_r * omega**2 * X_r + E_r * I_r * X_r.diff(z, 4) + k_f * X_r,
             F * sp.DiracDelta(z)),
    4: sp.Eq(k_f, k_p * (k_b - rho_l * omega**2) / (k_p + k_b - rho_l * omega**2)),
    5: sp.Eq(E_r * I_r * X_r.diff(z, 4) + (k_f - rho_r * A_r * omega**2) * X_r, 0),
    6: (sp.Eq(X_r.diff(z).subs(z, 0), 0), sp.Eq(-E_r * I_r * X_r.diff(z, 3).subs(z, 0), F / 2)),
    8: sp.Eq(k**4, (rho_r * A_r * omega**2 - k_f) / (E_r * I_r)),
    9: sp.Eq(X_r, C1 * sp.exp(k1 * z) + C2 * sp.exp(k2 * z)),
    10: (sp.Eq(C1, -(F / (E_r * I_r)) / (2 * k1 * (k2**2 - k1**2))),
         sp.Eq(C2, -(F / (E_r * I_r)) / (2 * k2 * (k1**2 - k2**2)))),
    11: sp.Eq(X_s, k_p / (k_p + k_b - rho_l * omega**2) * X_r),
    12: sp.Eq(F_b, sp.Integral(k_b * X_s, (z, -sp.oo, sp.oo))),
    13: sp.Eq(T_F, sp.Abs(F_b) / F),
    14: sp.Eq(M_w * x_w.diff(t, 2), -k_H * (x_w - x_rc + r)),
    15: sp.Eq(F, k_H * (X_w - X_rc + R)),
    16: sp.Eq(F, (-alpha_w * F - alpha_r * F + R) / alpha_c),
    17: sp.Eq(F, R / (alpha_w + alpha_c + alpha_r)),
}

#: The printed equations as they must be read: Eq. (2)'s d^2/dt^2 is the partial derivative
#: of x_s(z, t) (the mass layer's displacement depends on z too; Eq. (11) says how).
PRINTED_READ = MappingProxyType({**PRINTED, 2: PRINTED[2].subs(x_s_of_t, x_s)})
# read-only, so that no cell can change what the paper printed for the rest of a kernel (issue 24)
PRINTED = MappingProxyType(PRINTED)


# ----------------------------------------------------------------------------- Eqs. (1)-(4)
def lagrangian():
    """Lagrangian density of the track per metre of rail, with the load's work.

    Kinetic energy of the rail and the mass layer, minus the bending, pad and
    bearing energies, plus the work of the point load q x_r with
    q = F e^{i omega t} delta(z). (k_p, k_b are treated as real springs here;
    they become complex in the frequency domain, as in the paper.)
    """
    half = sp.Rational(1, 2)
    kinetic = half * rho_r * A_r * x_r.diff(t)**2 + half * rho_l * x_s.diff(t)**2
    potential = (half * E_r * I_r * x_r.diff(z, 2)**2 + half * k_p * (x_r - x_s)**2
                 + half * k_b * x_s**2)
    return kinetic - potential + F * _E * sp.DiracDelta(z) * x_r


def eq1_eq2(lagr):
    """Eqs. (1)-(2): the Euler-Lagrange equations of the Lagrangian density.

    Returned as ``Eq(lhs, rhs)`` with the load on the right, in the paper's
    arrangement (the Euler-Lagrange form ``... = 0`` times -1).
    """
    from sympy.calculus.euler import euler_equations

    el_rail, el_mass = euler_equations(lagr, [x_r, x_s], [z, t])
    rail = sp.expand(-el_rail.lhs)
    load = rail.coeff(sp.DiracDelta(z)) * sp.DiracDelta(z)
    return sp.Eq(rail - load, -load), sp.Eq(sp.expand(-el_mass.lhs), 0)


def harmonic(equation):
    """Put x = X(z) e^{i omega t} into an equation of motion; return ``lhs - rhs = 0`` / e^{i omega t}."""
    sub = {x_r: X_r * _E, x_s: X_s * _E}
    expr = (equation.lhs - equation.rhs).subs(sub).doit()
    return sp.expand(sp.simplify(expr / _E))


def eq11(eq2):
    """Eq. (11): Eq. (2) in the frequency domain has no z-derivative; solve it for X_s."""
    return sp.Eq(X_s, sp.solve(harmonic(eq2), X_s)[0])


def eq3_eq4(eq1, eq2):
    """Eqs. (3)-(4): eliminate X_s from the harmonic rail equation.

    Returns ``(eq3, eq4)``; Eq. (3) is written with the symbol k_f for the
    foundation's coefficient of X_r, and Eq. (4) says what k_f is.
    """
    rail = harmonic(eq1).subs(X_s, eq11(eq2).rhs)
    rail = sp.expand(rail)
    foundation = sp.factor(sp.simplify(rail.coeff(X_r) + rho_r * A_r * omega**2))
    rest = sp.expand(rail - rail.coeff(X_r) * X_r)
    eq3 = sp.Eq(-rho_r * A_r * omega**2 * X_r + rest + k_f * X_r + F * sp.DiracDelta(z),
                F * sp.DiracDelta(z))
    eq3 = sp.Eq(sp.expand(eq3.lhs), eq3.rhs)
    return eq3, sp.Eq(k_f, foundation)


# ----------------------------------------------------------------------------- Eqs. (5)-(10)
def localise(expr, var=z):
    """Apply g(z) delta^(n)(z) = sum_j (-1)^j C(n, j) g^(j)(0) delta^(n-j)(z) to every term."""
    out = 0
    for term in sp.Add.make_args(sp.expand(expr)):
        deltas = [a for a in term.atoms(sp.DiracDelta) if a.args[0] == var]
        if not deltas:
            out += term
            continue
        (d,) = deltas
        n = d.args[1] if len(d.args) > 1 else 0
        g = term / d
        for j in range(n + 1):
            gj = sp.diff(g, var, j).subs(var, 0)
            out += (-1)**j * comb(n, j) * gj * (sp.DiracDelta(var, n - j) if n - j else sp.DiracDelta(var))
    return sp.expand(out)


def eq5_eq6(eq3):
    """Eqs. (5)-(6) from Eq. (3) itself.

    Put the symmetric trial solution X = sum_j C_j e^{k_j |z|} into Eq. (3),
    written with Heaviside functions so that sympy produces the delta terms.
    The smooth part (z != 0) is Eq. (5); the distributional residual at z = 0
    must vanish term by term, which gives both conditions of Eq. (6).

    Returns
    -------
    SimpleNamespace
        ``eq5``; ``eq6`` (a tuple of two ``Eq``, at z = 0+); ``residual``
        (the delta-part of Eq. (3) with the trial solution, collected by the
        order of the delta); ``trial`` (the trial solution).
    """
    eq5 = sp.Eq(sp.expand(eq3.lhs), 0)  # for z != 0 the load term delta(z) is zero
    H = sp.Heaviside
    right = C1 * sp.exp(k1 * z) + C2 * sp.exp(k2 * z)
    trial = H(z) * right + H(-z) * right.subs(z, -z)
    operator = (eq3.lhs - eq3.rhs).subs(X_r, trial).doit()
    delta_part = localise(sp.expand(operator).subs({H(z): 0, H(-z): 0}))
    residual = sp.collect(delta_part, [sp.DiracDelta(z, n) for n in (3, 2, 1)] + [sp.DiracDelta(z)],
                          evaluate=False)
    # the conditions, in terms of X_r(0+): each delta order's coefficient vanishes
    d1 = right.diff(z).subs(z, 0)
    d3 = right.diff(z, 3).subs(z, 0)
    coeffs = {key: sp.factor(val) for key, val in residual.items()}
    slope = coeffs.get(sp.DiracDelta(z, 2), 0)
    shear = coeffs.get(sp.DiracDelta(z), 0)
    # slope = 2 E I X'(0+), shear = 2 E I X'''(0+) - F: check, then state them as Eq. (6)
    assert sp.simplify(slope - 2 * E_r * I_r * d1) == 0
    assert sp.simplify(shear - (2 * E_r * I_r * d3 - F)) == 0
    eq6 = (sp.Eq(slope_0, 0), sp.Eq(E_r * I_r * shear_0, F / 2))
    return SimpleNamespace(eq5=eq5, eq6=eq6, residual=coeffs, trial=trial, right=right,
                           conditions=(sp.Eq(d1, 0), sp.Eq(E_r * I_r * d3, F / 2)))


def eq7_eq8(eq5):
    """Eqs. (7)-(8): e^{kz} solves Eq. (5) exactly when k^4 = lambda.

    Returns ``(eq7, eq8, roots)``: the general solution with four constants, the
    characteristic equation solved for k^4, and its four roots in terms of lambda.
    """
    trial = sp.exp(k * z)
    char = sp.expand(sp.simplify(eq5.lhs.subs(X_r, trial).doit() / trial))
    k4 = sp.solve(char, k**4)[0]
    eq8 = sp.Eq(k**4, sp.factor(k4))
    roots = sp.solve(sp.Eq(k**4, lam), k)
    C3, C4 = sp.symbols("C_3 C_4")
    ks = sp.symbols("k_1:5")
    eq7 = sp.Eq(X_r, sum(c * sp.exp(kk * z) for c, kk in zip((C1, C2, C3, C4), ks)))
    return eq7, eq8, roots


def root_choice():
    """The two roots of k^4 = lambda kept in Eq. (9), and the proof that they decay.

    For a passive track Im k_f >= 0, so Im lambda <= 0: write
    lambda = |lambda| e^{-i theta} with theta in [0, pi]. The kept roots
    are k1 = -|lambda|^{1/4} e^{-i theta/4} and k2 = -i |lambda|^{1/4} e^{-i theta/4}.

    Returns
    -------
    SimpleNamespace
        ``k1``, ``k2`` as functions of (``modulus``, ``theta``); ``re_k1``,
        ``re_k2`` their real parts; ``proof`` a dict of statement -> bool,
        each established by sympy for theta in (0, pi]; ``of_lambda``:
        (k1, k2) as expressions in lambda (with |arg lambda| for theta) for
        lambdify.
    """
    modulus = sp.Symbol("varrho", positive=True)
    theta = sp.Symbol("theta", real=True)
    root = modulus**sp.Rational(1, 4) * sp.exp(-sp.I * theta / 4)
    kk1, kk2 = -root, -sp.I * root
    re1 = sp.simplify(sp.re(sp.expand_complex(kk1)))
    re2 = sp.simplify(sp.re(sp.expand_complex(kk2)))
    interval = sp.Interval.Lopen(0, sp.pi)
    positive = sp.Interval.open(0, sp.oo)
    # theta/4 in (0, pi/4]: cos > 0 and sin > 0 there, so both real parts are < 0
    proof = {
        "k1^4 = lambda": sp.simplify(sp.expand(kk1**4) - modulus * sp.exp(-sp.I * theta)) == 0,
        "k2^4 = lambda": sp.simplify(sp.expand(kk2**4) - modulus * sp.exp(-sp.I * theta)) == 0,
        "k1^2 = -k2^2": sp.simplify(kk1**2 + kk2**2) == 0,
        "Re k1 = -|lambda|^(1/4) cos(theta/4)": sp.simplify(re1 + modulus**sp.Rational(1, 4)
                                                       * sp.cos(theta / 4)) == 0,
        "Re k2 = -|lambda|^(1/4) sin(theta/4)": sp.simplify(re2 + modulus**sp.Rational(1, 4)
                                                       * sp.sin(theta / 4)) == 0,
        "cos(theta/4) > 0 for theta in (0, pi]": function_range(
            sp.cos(theta / 4), theta, interval).is_subset(positive),
        "sin(theta/4) > 0 for theta in (0, pi]": function_range(
            sp.sin(theta / 4), theta, interval).is_subset(positive),
        "theta = 0 (undamped, where m_r omega^2 > k_f): k2 = -i|k|, the outgoing wave":
            sp.simplify(kk2.subs(theta, 0) + sp.I * modulus**sp.Rational(1, 4)) == 0,
    }
    arg = sp.Abs(sp.arg(lam))
    of_lambda = tuple(e.subs({modulus: sp.Abs(lam), theta: arg}) for e in (kk1, kk2))
    return SimpleNamespace(k1=kk1, k2=kk2, modulus=modulus, theta=theta, re_k1=re1, re_k2=re2,
                           proof=proof, of_lambda=of_lambda)


def eq9(eq7):
    """Eq. (9): keep the two decaying (or outgoing) waves, C3 = C4 = 0, for z > 0."""
    C3, C4 = sp.symbols("C_3 C_4")
    ks = sp.symbols("k_1:5")
    rhs = eq7.rhs.subs({C3: 0, C4: 0}).subs({ks[0]: k1, ks[1]: k2})
    return sp.Eq(X_r, rhs)


def eq10(eq9_, eq6_):
    """Eq. (10): C1, C2 from the two conditions of Eq. (6) applied to Eq. (9) at z = 0+.

    ``eq6_`` is Eq. (6) as :func:`eq5_eq6` derives it, in terms of the slope and the
    third derivative just right of the load (``slope_0``, ``shear_0``); both are
    taken from Eq. (9), the solution for z > 0.
    """
    at_load = {slope_0: eq9_.rhs.diff(z).subs(z, 0), shear_0: eq9_.rhs.diff(z, 3).subs(z, 0)}
    sol = sp.solve([e.subs(at_load) for e in eq6_], [C1, C2], dict=True)[0]
    return tuple(sp.Eq(c, sp.factor(sol[c])) for c in (C1, C2))


def point_receptance(eq9_, eq10_):
    """X_r(0)/F from Eqs. (9)-(10): -1 / (2 E I k1 k2 (k1 + k2))."""
    sub = {e.lhs: e.rhs for e in eq10_}
    return sp.factor(sp.simplify(eq9_.rhs.subs(sub).subs(z, 0) / F))


# ----------------------------------------------------------------------------- Eqs. (12)-(13)
def eq12(eq9_, eq10_, eq11_, eq4_, eq8_):
    """Eq. (12) integrated in closed form, and the pad force with it.

    integral of X_r over z = 2 integral_0^oo (C1 e^{k1 z} + C2 e^{k2 z}) dz
    = -2 (C1/k1 + C2/k2) (Re k < 0). With k2 = i k1 (so k2^2 = -k1^2) and
    k1^4 = lambda of Eq. (8), E_r I_r drops out.

    Returns
    -------
    SimpleNamespace
        ``rail_integral`` (integral X_r dz / F, in k1, k2); ``rail_integral_lambda``
        (after the root relations); ``bearing`` (F_b/F) and ``pad`` (F_pad/F) in
        k_p, k_b, rho_l, m_r omega^2; ``eq12`` (``Eq(F_b, ...)``); ``delta``
        (their common denominator).
    """
    sub = {e.lhs: e.rhs for e in eq10_}
    branch = eq9_.rhs.subs(sub)
    half_integral = sum(-c / kk for c, kk in ((sub[C1], k1), (sub[C2], k2)))
    # check it with sympy's integral, for decaying waves k = -a (a > 0)
    decaying = {k1: -sp.Symbol("a1", positive=True), k2: -sp.Symbol("a2", positive=True)}
    integral = sp.integrate(branch.subs(decaying), (z, 0, sp.oo))
    assert sp.simplify(integral - half_integral.subs(decaying)) == 0
    rail_integral = sp.factor(sp.simplify(2 * half_integral / F))
    after = sp.simplify(rail_integral.subs(k2, sp.I * k1))
    # only k1^4 is left, so any fourth root of lambda will do here: the root choice does not matter
    after = sp.simplify(after.subs(k1, lam**sp.Rational(1, 4)))
    after = sp.simplify(after.subs(lam, eq8_.rhs))
    ratio = eq11_.rhs / X_r  # X_s / X_r
    bearing = sp.factor(sp.simplify((k_b * ratio * after).subs(k_f, eq4_.rhs)))
    pad = sp.factor(sp.simplify((k_f * after).subs(k_f, eq4_.rhs)))
    m_r = sp.Symbol("m_r", positive=True)
    bearing_m = sp.factor(bearing.subs(rho_r, m_r / A_r))
    pad_m = sp.factor(pad.subs(rho_r, m_r / A_r))
    delta = sp.expand(sp.fraction(sp.together(bearing_m))[1])
    if delta.could_extract_minus_sign():
        delta = -delta
    return SimpleNamespace(rail_integral=rail_integral, rail_integral_lambda=after,
                           bearing=bearing_m, pad=pad_m, delta=delta,
                           eq12=sp.Eq(F_b, F * bearing_m), m_r=m_r)


def eq13(eq12_):
    """Eq. (13), T_F = |F_b|/F, from the closed form of Eq. (12), and its single-mass limit.

    Returns
    -------
    SimpleNamespace
        ``eq13`` (``Eq(T_F, |F_b/F|)``); ``single_mass`` (the limit of a massless
        rail, m_r -> 0, whatever the pad: k_b/(k_b - rho_l omega^2)); ``crossing``
        (the omega where the single-mass |T_F| = 1 above resonance, for a real k_b);
        ``k_b_real`` (that real, positive k_b symbol).
    """
    ratio = eq12_.bearing
    single = sp.factor(sp.limit(ratio, eq12_.m_r, 0))  # k_p cancels: the pad does not matter
    kb_r = sp.Symbol("k_b", positive=True)
    single_real = single.subs(k_b, kb_r)
    crossing = [s for s in sp.solve(sp.Eq(-single_real, 1), omega) if s.is_positive]
    return SimpleNamespace(eq13=sp.Eq(T_F, sp.Abs(ratio)), single_mass=single,
                           crossing=crossing[0], k_b_real=kb_r)


def two_mass_frequencies(eq12_):
    """Natural frequencies of the two-mass system behind Eq. (12), rad/s.

    The zeros of the common denominator Delta of F_b/F and F_pad/F: the rail
    mass m_r on the pad k_p over the mass layer rho_l on the bearing k_b, per
    metre. Also obtained independently as det(K - omega^2 M) = 0.

    Returns
    -------
    SimpleNamespace
        ``lower``, ``upper`` (omega, expressions in k_p, k_b, rho_l, m_r);
        ``det`` (det(K - omega^2 M)); ``K``, ``M`` (matrices).
    """
    m_r = eq12_.m_r
    K = sp.Matrix([[k_p, -k_p], [-k_p, k_p + k_b]])
    M = sp.diag(m_r, rho_l)
    w2 = sp.Symbol("omega2", positive=True)
    det = sp.expand((K - w2 * M).det())
    sols = sp.solve(det, w2)
    sols = sorted(sols, key=lambda s: sp.N(s.subs({k_p: 1e8, k_b: 2.5e7, rho_l: 300, m_r: 60})))
    return SimpleNamespace(lower=sp.sqrt(sols[0]), upper=sp.sqrt(sols[1]), det=det, K=K, M=M,
                           omega2=w2, m_r=m_r)


# ----------------------------------------------------------------------------- Eqs. (14)-(17)
def eq14():
    """Eq. (14) from the wheel's free-body diagram (positions measured downward).

    The wheel's contact point is at x_w. The rail's running surface is at
    x_r - r: an asperity (r > 0) raises the surface. The contact spring is
    compressed by (wheel position) - (surface position) and pushes the wheel
    up (negative) by k_H times that. Newton: M_w x_w'' = that force.
    """
    surface = x_rc - r
    compression = x_w - surface
    force_on_wheel = -k_H * compression
    return sp.Eq(M_w * x_w.diff(t, 2), force_on_wheel)


def eq15(eq14_):
    """Eq. (15): the force on the rail is the contact spring's force, in the frequency domain.

    The spring pushes the rail down with the force it pushes the wheel up with:
    F = -(right-hand side of Eq. 14), then x = X e^{i omega t}.
    """
    sub = {x_w: X_w * _E, x_rc: X_rc * _E, r: R * _E}
    force = sp.expand(sp.simplify((-eq14_.rhs).subs(sub).doit() / _E))
    return sp.Eq(F, sp.factor(force))


def wheel_receptance():
    """alpha^w of the wheel on its primary suspension with the bogie above, m/N.

    Free bodies of the wheel (M_w, force f_w) and the bogie (M_B) joined by the
    suspension K_s = k_ps + i omega c_ps; alpha^w = X_w / f_w.
    """
    Xw, XB, fw = sp.symbols("X_w X_B f_w")
    Ks = k_ps + sp.I * omega * c_ps
    wheel = sp.Eq(-M_w * omega**2 * Xw + Ks * (Xw - XB), fw)
    bogie = sp.Eq(-M_B * omega**2 * XB + Ks * (XB - Xw), 0)
    sol = sp.solve([wheel, bogie], [Xw, XB], dict=True)[0]
    return sp.factor(sp.simplify(sol[Xw] / fw))


def eq16(eq15_):
    """Eq. (16): X_w = -alpha^w F (the contact pushes the wheel up), X_r = alpha^r F, k_H = 1/alpha^c."""
    return sp.Eq(F, eq15_.rhs.subs({X_w: -alpha_w * F, X_rc: alpha_r * F, k_H: 1 / alpha_c}))


def eq17(eq16_):
    """Eq. (17): Eq. (16) solved for F."""
    return sp.Eq(F, sp.factor(sp.solve(eq16_, F)[0]))


# ----------------------------------------------------------------------------- the whole chain
_CHAIN = None
_CACHE_VERSION = 1


def _cache_file():
    """Where :func:`chain` keeps its results on this machine, or None if caching is switched off.

    ``$RAILVIB_CACHE_DIR`` if set (an empty value switches the cache off), else
    ``$XDG_CACHE_HOME/railvib`` or ``~/.cache/railvib``. The file's name holds a hash of this
    module's and :mod:`railvib_lib.symbols`' source and of the sympy and Python versions, so
    a changed derivation (or a new sympy) is derived afresh, never read from a stale file.
    """
    import hashlib
    import os
    import sys
    from pathlib import Path

    root = os.environ.get("RAILVIB_CACHE_DIR")
    if root is None:
        root = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "railvib"
    elif not root.strip():
        return None
    here = Path(__file__).resolve().parent
    digest = hashlib.sha256()
    for name in ("derivation.py", "symbols.py"):
        digest.update((here / name).read_bytes())
    digest.update(f"{sp.__version__} {sys.version_info[:3]} {_CACHE_VERSION}".encode())
    return Path(root) / f"chain-{digest.hexdigest()[:20]}.pickle"


def _build_chain():
    """Run every step once: a namespace with one entry per step."""
    c = SimpleNamespace()
    c.lagrangian = lagrangian()
    c.eq1, c.eq2 = eq1_eq2(c.lagrangian)
    c.eq11 = eq11(c.eq2)
    c.eq3, c.eq4 = eq3_eq4(c.eq1, c.eq2)
    c.bc = eq5_eq6(c.eq3)
    c.eq5, c.eq6 = c.bc.eq5, c.bc.eq6
    c.eq7, c.eq8, c.roots = eq7_eq8(c.eq5)
    c.root_choice = root_choice()
    c.eq9 = eq9(c.eq7)
    c.eq10 = eq10(c.eq9, c.eq6)
    c.point_receptance = point_receptance(c.eq9, c.eq10)
    c.eq12 = eq12(c.eq9, c.eq10, c.eq11, c.eq4, c.eq8)
    c.eq13 = eq13(c.eq12)
    c.two_mass = two_mass_frequencies(c.eq12)
    c.eq14 = eq14()
    c.eq15 = eq15(c.eq14)
    c.eq16 = eq16(c.eq15)
    c.eq17 = eq17(c.eq16)
    c.wheel_receptance = wheel_receptance()
    c.final = _final_expressions(c)
    return c


def chain(cache=True):
    """Run every step once and return them: a namespace with one entry per step.

    The steps take a few seconds of sympy. Their results are kept in memory and, with
    ``cache=True``, in a file on this machine (:func:`_cache_file`), so that each notebook
    does not derive them again: the file is a pickle of exactly what the steps returned,
    keyed on this module's source. ``cache=False`` derives everything afresh (and neither
    reads nor writes the file); the tests compare the two.

    Each call returns a copy of the namespaces (the sympy expressions, which cannot change, are
    shared): ``c.point_receptance *= 2`` changes that copy only, never what later calls, the
    library's :func:`evaluate` or the exercises' checks see.
    """
    if not cache:
        return _build_chain()
    return _copied(_shared_chain())


def _copied(obj):
    """A copy of the chain's containers (namespaces, dicts, lists), sharing the expressions."""
    if isinstance(obj, SimpleNamespace):
        return SimpleNamespace(**{k: _copied(v) for k, v in vars(obj).items()})
    if isinstance(obj, dict):
        return {k: _copied(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [_copied(v) for v in obj]
    if isinstance(obj, tuple) and not hasattr(obj, "_fields"):
        return tuple(_copied(v) for v in obj)
    return obj


def _shared_chain():
    """The chain, built or read from the disk cache once per process (not to be changed)."""
    global _CHAIN
    if _CHAIN is not None:
        return _CHAIN
    import os
    import pickle

    path = _cache_file()
    if path is not None and path.is_file():
        try:
            _CHAIN = pickle.loads(path.read_bytes())
            return _CHAIN
        except Exception:  # a truncated or foreign file: derive again and rewrite it
            pass
    _CHAIN = _build_chain()
    if path is not None:
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(f".{os.getpid()}.tmp")
            tmp.write_bytes(pickle.dumps(_CHAIN))
            os.replace(tmp, path)
        except OSError:  # a read-only home: the chain still works, uncached
            pass
    return _CHAIN


NAMES = ("rail_receptance", "mass_receptance", "pad_force", "bearing_force", "interaction_force")
_FUNCS = {}
_FUNCS_LOCK = threading.Lock()


def _final_expressions(c):
    """The chain's final expressions and their arguments, ready for lambdify: name -> (args, expr)."""
    kk1, kk2 = c.root_choice.of_lambda
    lam_expr = c.eq8.rhs.subs(c.eq4.lhs, c.eq4.rhs)
    x0 = c.point_receptance.subs({k1: kk1, k2: kk2}).subs(lam, lam_expr)
    ratio = c.eq11.rhs / X_r
    track_args = (omega, E_r, I_r, rho_r, A_r, k_p, k_b, rho_l)
    m_r = c.eq12.m_r
    out = {
        "rail_receptance": (track_args, x0),
        "mass_receptance": (track_args, x0 * ratio),
        "pad_force": ((omega, m_r, k_p, k_b, rho_l), c.eq12.pad),
        "bearing_force": ((omega, m_r, k_p, k_b, rho_l), c.eq12.bearing),
    }
    # Eq. (17) with the chain's wheel; multiplied through by 1/alpha^w so that it is finite at 0 Hz
    stiffness = sp.factor(1 / c.wheel_receptance)  # K_w = 1/alpha^w, zero at 0 Hz
    force = sp.cancel(R * stiffness / (1 + stiffness * (alpha_c + alpha_r))).subs(alpha_c, 1 / k_H)
    assert sp.simplify(force - c.eq17.rhs.subs({alpha_w: c.wheel_receptance,
                                                  alpha_c: 1 / k_H})) == 0
    out["interaction_force"] = ((omega, alpha_r, R, M_w, M_B, k_ps, c_ps, k_H), force)
    return out


def _functions():
    """Lambdify the chain's final expressions once.

    Built into a local dictionary and published whole, under a lock: another thread never sees
    the cache before it holds every function (issue 24: a second thread used to get a KeyError).
    """
    if len(_FUNCS) == len(NAMES):
        return _FUNCS
    with _FUNCS_LOCK:
        if len(_FUNCS) != len(NAMES):
            funcs = {name: sp.lambdify(args, expr, "numpy")
                     for name, (args, expr) in _shared_chain().final.items()}
            _FUNCS.update(funcs)
    return _FUNCS


def evaluate(name, track, f, wheel=None):
    """Evaluate the chain's final expression ``name`` on a track, as a complex array over ``f``.

    Parameters
    ----------
    name : {"rail_receptance", "mass_receptance", "pad_force", "bearing_force",
            "interaction_force"}
        X_r(0)/F (m/N, Eqs. 9-10), X_s(0)/F (m/N, Eq. 11), F_pad/F and F_b/F
        (dimensionless, Eq. 12), or the wheel/rail force for a roughness of
        1 micrometre (N, Eq. 17; needs ``wheel``).
    track : railvib_lib.Track
        The track. Its layers' complex dynamic stiffnesses enter as numbers per
        frequency; the rail's E_r (times 1 + i eta_r), I_r, rho_r, A_r as numbers.
    f : float or array_like
        Frequency in Hz (>= 0).
    wheel : railvib_lib.Wheel, optional
        Required for ``"interaction_force"``.

    Returns
    -------
    numpy.ndarray of complex
        Shape of ``f``.

    Raises
    ------
    ValueError
        Where the closed form is not finite (0/0 at an undamped resonance, an overflow at an
        absurd frequency): never a silent NaN.

    Notes
    -----
    The wavenumbers are the chain's :func:`root_choice`: k1 = -|lambda|^{1/4}
    e^{-i theta/4}, k2 = -i |lambda|^{1/4} e^{-i theta/4} with theta = |arg lambda|.
    For a passive track (Im lambda <= 0) these decay, or radiate outwards when
    undamped, also below the cut-on where lambda < 0.
    """
    from ._validation import as_frequencies
    from .parameters import Track
    from .wheel import Wheel

    if name not in NAMES:
        raise ValueError(f"name must be one of {NAMES}; got name = {name!r}.")
    if not isinstance(track, Track):
        raise ValueError(f"track must be a railvib_lib.Track; got track = {track!r}.")
    f = as_frequencies(f)
    fns = _functions()
    w = 2.0 * np.pi * f
    kp = np.asarray(track.pad.dynamic_stiffness(f), dtype=complex)
    kb = np.asarray(track.bearing.dynamic_stiffness(f), dtype=complex)
    rail = track.rail
    e_complex = rail.youngs_modulus * (1.0 + 1j * rail.loss_factor)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        if name in ("pad_force", "bearing_force"):
            out = fns[name](w, rail.mass_per_length, kp, kb, track.mass)
        else:
            args = (w, e_complex, rail.second_moment, rail.density, rail.area, kp, kb, track.mass)
            if name == "interaction_force":
                if not isinstance(wheel, Wheel):
                    raise ValueError("the interaction force needs a wheel (e.g. PAPER_WHEEL); "
                                     f"got wheel = {wheel!r}.")
                alpha = fns["rail_receptance"](*args)
                m_b, k_s, c_s = wheel.bogie_mass, wheel.suspension_stiffness, wheel.suspension_damping
                if k_s == 0 and c_s == 0:  # no suspension: the bogie is not connected
                    m_b, k_s = 0.0, 1.0
                out = fns[name](w, alpha, 1e-6, wheel.mass, m_b, k_s, c_s, wheel.contact_stiffness)
            else:
                out = fns[name](*args)
    out = np.asarray(np.broadcast_to(out, f.shape), dtype=complex)
    from ._validation import check_finite_result

    # never a silent NaN: the chain's expression is 0/0 or overflows at an undamped resonance
    # (where the library returns its limit) and at absurd frequencies (which it refuses)
    return check_finite_result(
        f"derivation.evaluate({name!r})", out, f,
        "the chain's closed form is not a number there: it is 0/0 at an undamped resonance of the "
        "track (the library's functions return the limit, e.g. 0 at the blocked resonance) or it "
        "overflows at an absurd input (such as 1e300 Hz); give the layers a loss factor or move "
        "the frequency")
