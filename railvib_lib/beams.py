"""Green's functions of an infinite Euler or Timoshenko beam, free or on a continuous foundation.

Shared by the continuous track (Eqs. 9-10 of the paper, and their Timoshenko
version) and the discrete-sleeper model. The foundation enters only through
q = rho A omega^2 - k_f (the paper's Eq. 8 has k^4 = q / E I).
"""

from __future__ import annotations

import numpy as np

BEAMS = ("euler", "timoshenko")


def check_beam(beam: str) -> str:
    if beam not in BEAMS:
        raise ValueError(f"beam must be one of {BEAMS}; got beam = {beam!r}.")
    return beam


def decaying_pair(lam):
    """The two roots of k^4 = lam with Re k <= 0 (outgoing if Re k = 0), as (k1, k2)."""
    # k^2 = +-p with p = sqrt(lam). Take the root with Im p <= 0: a passive
    # foundation has Im k_f >= 0, so Im lam <= 0 and then this is the
    # principal root; flipping the sign when Im p > 0 only guards against
    # the sign of a zero imaginary part (undamped track) and leaves the set
    # {p, -p} unchanged.
    p = np.sqrt(np.asarray(lam, dtype=complex))
    p = np.where(p.imag > 0.0, -p, p)
    s = np.sqrt(p)  # arg s in (-pi/2, 0]
    return -s, -1j * s  # k1^2 = p, Re k1 < 0;  k2^2 = -p, Re k2 <= 0 (k2 = -i|k2| if 0: outgoing)


def timoshenko_pair(rail, w2, q):
    """The two decaying wavenumbers of a Timoshenko beam with q = rho A omega^2 - k_f.

    Dispersion (w, phi ~ e^{kx}): E I kappa G A s^2 + (E I q + rho I omega^2 kappa G A) s
    + q (rho I omega^2 - kappa G A) = 0 with s = k^2.
    """
    ei, gak = rail.complex_bending_stiffness, rail.complex_shear_stiffness
    ri = rail.density * rail.second_moment
    a = ei * gak
    b = ei * q + ri * w2 * gak
    c = q * (ri * w2 - gak)
    disc = np.sqrt(b * b - 4 * a * c + 0j)
    big = -0.5 * (b + np.where((np.conj(b) * disc).real >= 0, disc, -disc))  # no cancellation
    with np.errstate(divide="ignore", invalid="ignore"):
        roots = (big / a, c / big)
    out = []
    for s in roots:
        k = -np.sqrt(s + 0j)
        out.append(np.where((k.real == 0) & (k.imag > 0), -k, k))  # undamped propagating: the outgoing wave
    return out[0], out[1]


def beam_green(rail, w2, q, ax, beam):
    """Displacement at distance |x| = ax for a unit point force, m/N.

    w2 (omega^2) and q have shape (nf,); ax any shape; result (nf,) + ax.shape.
    Euler: Eqs. (9)-(10) with k^4 = q / E I. Timoshenko: w = A1 e^{k1|x|} + A2 e^{k2|x|}
    with phi(0+) = 0 and the shear force -F/2 at 0+.
    """
    extra = (None,) * np.ndim(ax)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        if beam == "euler":
            ei = rail.complex_bending_stiffness
            k1, k2 = decaying_pair(q / ei)
            k1, k2 = k1[(...,) + extra], k2[(...,) + extra]
            c1 = -1.0 / (2.0 * ei * k1 * (k2**2 - k1**2))
            c2 = -1.0 / (2.0 * ei * k2 * (k1**2 - k2**2))
            return c1 * np.exp(k1 * ax) + c2 * np.exp(k2 * ax)
        k1, k2 = timoshenko_pair(rail, w2, q)
        gak = rail.complex_shear_stiffness
        r1, r2 = k1 + q / (gak * k1), k2 + q / (gak * k2)  # Phi / W of each wave
        a1 = 1.0 / (2.0 * q) / (1.0 / k1 - r1 / (r2 * k2))
        a2 = -a1 * r1 / r2
        a1, a2, k1, k2 = (v[(...,) + extra] for v in (a1, a2, k1, k2))
        return a1 * np.exp(k1 * ax) + a2 * np.exp(k2 * ax)
