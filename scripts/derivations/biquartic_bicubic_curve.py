#!/usr/bin/python3
"""Seed 001 Sec. 4.2: the edge curve of the bicubic variant (src/biquartic/bicubic_curve.hpp).

With the linear normal N = (1-x) n0 + x n1 (4.69) and the cubic Hermite curve X, N . X' is a
cubic; t0 . n0 = t1 . n1 = 0 make it vanish at the ends, two interior points make it vanish
identically (4.70-4.79); the two remaining degrees of freedom minimize int |X''|^2 (4.80-4.82).
Checks symbolically that N . X' has degree 3 with the stated end values, and shows the
degenerate case: n0 = n1 = n with n . (p1 - p0) != 0 gives n . X'(x) = 6x(1-x) n . (p1-p0)
at any tangents orthogonal to n, so no curve exists (the C++ code reports the edge).
Run: /usr/bin/python3 scripts/derivations/biquartic_bicubic_curve.py
"""
import sympy as sp

x = sp.symbols('x')
p0, p1, t0, t1, n0, n1 = (sp.Matrix(sp.symbols(f'{s}_0:3')) for s in
                          ('p0', 'p1', 't0', 't1', 'n0', 'n1'))
X = (1 - 3 * x**2 + 2 * x**3) * p0 + (3 * x**2 - 2 * x**3) * p1 + \
    (x - 2 * x**2 + x**3) * t0 + (x**3 - x**2) * t1
N = (1 - x) * n0 + x * n1
q = sp.expand(N.dot(X.diff(x)))
assert sp.degree(q, x) == 3
assert sp.simplify(q.subs(x, 0) - n0.dot(t0)) == 0 and sp.simplify(q.subs(x, 1) - n1.dot(t1)) == 0
print("N . X' is a cubic equal to n0.t0 at 0 and n1.t1 at 1: ok")
n = sp.Matrix(sp.symbols('n_0:3'))
qd = sp.expand(n.dot(X.diff(x)))
# impose n.t0 = n.t1 = 0 by substituting the last component of t0, t1
sol = {t0[2]: -(n[0] * t0[0] + n[1] * t0[1]) / n[2], t1[2]: -(n[0] * t1[0] + n[1] * t1[1]) / n[2]}
assert sp.simplify(qd.subs(sol) - 6 * x * (1 - x) * n.dot(p1 - p0)) == 0
print("degenerate case: n . X' = 6 x (1-x) n.(p1 - p0) whatever the tangents: ok")
