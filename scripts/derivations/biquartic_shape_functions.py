#!/usr/bin/python3
"""Seed 001 Fig. 5 / Tables 1-4: the five 1-D shape functions and the quantities the C++ code
(src/biquartic/shape_functions.hpp, biquartic_patch.cpp) computes from them.

Prints the monomial rows, the degree-4 Bernstein coefficients, the Gram matrices
int f_i^(k) f_j^(k) for k = 0, 1, 2 (exact rationals; the thin-plate energy (3.54) of
sum c_ij f_i(u) f_j(v) is sum c_ij . c_kl [G2_ik G0_jl + 2 G1_ik G1_jl + G0_ik G2_jl]), and
checks the magnitudes visible in Figs. 7, 14, 15: face function B(u)B(v) peaks at 1/256
(~3.9e-3), twist T0(u)T0(v) at (4/27)^2 (~0.022), edge B(u)T0(v) at 4/27/16 (~0.0093).
Run: /usr/bin/python3 scripts/derivations/biquartic_shape_functions.py
"""
import sympy as sp

x = sp.symbols('x')
f = [1 - 3 * x**2 + 2 * x**3, 3 * x**2 - 2 * x**3, x - 2 * x**2 + x**3, x**3 - x**2,
     x**2 * (1 - x)**2]
names = ['H0', 'H1', 'T0', 'T1', 'B']
ends = [(1, 0, 0, 0), (0, 0, 1, 0), (0, 1, 0, 0), (0, 0, 0, 1), (0, 0, 0, 0)]
for fi, e in zip(f, ends):
    d = sp.diff(fi, x)
    assert (fi.subs(x, 0), d.subs(x, 0), fi.subs(x, 1), d.subs(x, 1)) == e
print("end conditions: ok")
for n_, fi in zip(names, f):
    p = sp.Poly(sp.expand(fi), x).all_coeffs()[::-1]
    p += [0] * (5 - len(p))
    bern = [sum(p[k] * sp.binomial(j, k) / sp.binomial(4, k) for k in range(5)) for j in range(5)]
    check = sum(bern[j] * sp.binomial(4, j) * x**j * (1 - x)**(4 - j) for j in range(5))
    assert sp.expand(check - fi) == 0
    print(f"{n_}: monomial {p}  Bernstein {bern}")
for k in range(3):
    G = sp.Matrix(5, 5, lambda i, j: sp.integrate(sp.diff(f[i], x, k) * sp.diff(f[j], x, k),
                                                  (x, 0, 1)))
    print(f"G{k} =", G.tolist())
peak = lambda e: sp.maximum(e, x, sp.Interval(0, 1))
assert peak(f[4]) == sp.Rational(1, 16) and peak(f[2]) == sp.Rational(4, 27)
print("face peak", float(sp.Rational(1, 256)), "twist peak", float(sp.Rational(4, 27)**2),
      "edge peak", float(sp.Rational(4, 27) / 16))
