"""The paper's symbols for sympy, shared by all notebooks.

Assumptions: lengths, masses, moduli and the circular frequency are positive;
the layer stiffnesses k_p and k_b are left general because they are complex
(k (1 + i eta)); z and t are real.
"""

import sympy as sp

__all__ = [
    "z", "t", "omega", "F", "rho_r", "A_r", "E_r", "I_r", "rho_l", "k_p", "k_b", "k_f", "k",
    "k1", "k2", "C1", "C2", "x_r", "x_s", "X_r", "X_s", "m_r",
]

z, t = sp.symbols("z t", real=True)
omega = sp.Symbol("omega", positive=True)
F = sp.Symbol("F", positive=True)
rho_r, A_r, E_r, I_r = sp.symbols("rho_r A_r E_r I_r", positive=True)
rho_l = sp.Symbol("rho_l", positive=True)
m_r = sp.Symbol("m_r", positive=True)  # rho_r A_r, rail mass per metre
k_p, k_b = sp.symbols("k_p k_b", nonzero=True)
k_f = sp.Symbol("k_f")
k, k1, k2 = sp.symbols("k k_1 k_2", nonzero=True)
C1, C2 = sp.symbols("C_1 C_2")

x_r = sp.Function("x_r")(z, t)  # rail displacement, downward positive
x_s = sp.Function("x_s")(z, t)  # sleeper/slab displacement
X_r = sp.Function("X_r")(z)  # complex amplitudes, x = X e^{i omega t}
X_s = sp.Function("X_s")(z)
