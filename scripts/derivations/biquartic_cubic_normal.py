#!/usr/bin/python3
"""Seed 001 Sec. 3.1.2 and Appendix A: the cubic normal field along an edge curve.

Re-derives what the report's lost symbols said (src/biquartic/cubic_normal.hpp):
  N(x) = (1-x) n0 + x n1 + phi2(x) a2 + phi3(x) a3        (3.32)
with phi2 = x(x-1), phi3 = x(x-1)(2x-1) (integrated Legendre: phi2' = P1(2x-1),
phi3' = P2(2x-1)), so that
  int_0^1 |N'|^2 = |n1-n0|^2 + |a2|^2/3 + |a3|^2/5          (3.38-3.39)
(the cross terms vanish: int phi_i' = 0 and int phi2' phi3' = 0). The Lagrange system (3.40)
for "minimize the energy subject to N . X' = 0 at four interior points" is therefore the
minimum weighted-norm solution of a 4 x 6 linear system, which the C++ code gets from a
complete orthogonal decomposition. Checks:
 1. the energy identity, symbolically;
 2. N . X' is a quintic vanishing at both ends when t0 . n0 = t1 . n1 = 0 (so 4 interior
    conditions make it vanish identically);
 3. KKT solution (10 x 10, as in the paper) == weighted pseudo-inverse, numerically;
 4. Appendix A: p1 = 0, p2 = (0,1,0), n1 = (0,0,1), n2 = (1,eps,0)/|.|; as eps -> 0 the
    constraint matrix loses rank 2 and the solution converges to the segment with the
    linear normal field (x, 0, 1-x), the gap shrinking like eps.
Run: /usr/bin/python3 scripts/derivations/biquartic_cubic_normal.py
"""
import numpy as np
import sympy as sp

x = sp.symbols('x')
phi2 = x * (x - 1)
phi3 = x * (x - 1) * (2 * x - 1)
assert sp.expand(sp.diff(phi2, x) - sp.legendre(1, 2 * x - 1)) == 0
assert sp.expand(sp.diff(phi3, x) - sp.legendre(2, 2 * x - 1)) == 0

n0 = sp.Matrix(sp.symbols('n0_0:3'))
n1 = sp.Matrix(sp.symbols('n1_0:3'))
a2 = sp.Matrix(sp.symbols('a2_0:3'))
a3 = sp.Matrix(sp.symbols('a3_0:3'))
N = (1 - x) * n0 + x * n1 + phi2 * a2 + phi3 * a3
dN = N.diff(x)
energy = sp.integrate(sp.expand(dN.dot(dN)), (x, 0, 1))
claim = (n1 - n0).dot(n1 - n0) + a2.dot(a2) / 3 + a3.dot(a3) / 5
assert sp.simplify(energy - claim) == 0
print("energy identity (3.38-3.39): ok")

# 2. N . X' with Eq. 4.58-type tangents vanishes at the ends
p0 = sp.Matrix(sp.symbols('p0_0:3'))
p1 = sp.Matrix(sp.symbols('p1_0:3'))
t0 = sp.Matrix(sp.symbols('t0_0:3'))
t1 = sp.Matrix(sp.symbols('t1_0:3'))
H0, H1 = 1 - 3 * x**2 + 2 * x**3, 3 * x**2 - 2 * x**3
T0, T1 = x - 2 * x**2 + x**3, x**3 - x**2
X = H0 * p0 + H1 * p1 + T0 * t0 + T1 * t1
q = sp.expand(N.dot(X.diff(x)))
assert sp.degree(q, x) == 5
assert sp.simplify(q.subs(x, 0) - n0.dot(t0)) == 0
assert sp.simplify(q.subs(x, 1) - n1.dot(t1)) == 0
print("N . X' is a quintic equal to n0.t0 at 0 and n1.t1 at 1: ok")


def hermite_derivative(P0, T0v, P1, T1v, s):
    return ((-6 * s + 6 * s * s) * P0 + (6 * s - 6 * s * s) * P1 +
            (1 - 4 * s + 3 * s * s) * T0v + (3 * s * s - 2 * s) * T1v)


def end_tangent(p, n, qq):
    c = qq - p
    v = c - c.dot(n) * n
    return np.linalg.norm(c) / np.linalg.norm(v) * v


def solve(P0, N0, P1, N1, kkt=False):
    T0v = end_tangent(P0, N0, P1)
    T1v = -end_tangent(P1, N1, P0)
    nodes = 0.5 + 0.5 * np.polynomial.legendre.leggauss(4)[0]
    A = np.zeros((4, 6))
    b = np.zeros(4)
    for k, s in enumerate(nodes):
        d = hermite_derivative(P0, T0v, P1, T1v, s)
        d /= np.linalg.norm(d)
        A[k, :3] = s * (s - 1) * d
        A[k, 3:] = s * (s - 1) * (2 * s - 1) * d
        b[k] = -((1 - s) * N0 + s * N1).dot(d)
    W = np.diag([1 / 3.] * 3 + [1 / 5.] * 3)
    if kkt:  # the paper's 10 x 10 Lagrange system (3.40)
        K = np.block([[2 * W, A.T], [A, np.zeros((4, 4))]])
        sol = np.linalg.lstsq(K, np.concatenate([np.zeros(6), b]), rcond=1e-13)[0]
        return sol[:6], (T0v, T1v)
    S = np.diag(1 / np.sqrt(np.diag(W)))
    y = np.linalg.lstsq(A @ S, b, rcond=1e-13)[0]
    return S @ y, (T0v, T1v)


rng = np.random.default_rng(3)
for _ in range(10):
    P0, P1 = rng.normal(size=3), rng.normal(size=3)
    o = np.cross(P1 - P0, rng.normal(size=3))
    N0 = o / np.linalg.norm(o) + 0.3 * rng.normal(size=3)
    N1 = o / np.linalg.norm(o) + 0.3 * rng.normal(size=3)
    N0 /= np.linalg.norm(N0)
    N1 /= np.linalg.norm(N1)
    a_kkt, _ = solve(P0, N0, P1, N1, kkt=True)
    a_pinv, _ = solve(P0, N0, P1, N1)
    assert np.abs(a_kkt - a_pinv).max() < 1e-9, (a_kkt, a_pinv)
print("KKT system (3.40) == weighted least-norm solution: ok")

# 4. Appendix A
P0, P1, N0 = np.zeros(3), np.array([0., 1, 0]), np.array([0., 0, 1])
print(" eps      max|N - (x,0,1-x)|   /eps    max|X - x p2|")
for eps in [1, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6]:
    N1 = np.array([1, eps, 0.]) / np.hypot(1, eps)
    a, (T0v, T1v) = solve(P0, N0, P1, N1)
    gapN = gapX = 0
    for s in np.linspace(0, 1, 101):
        Nv = (1 - s) * N0 + s * N1 + s * (s - 1) * a[:3] + s * (s - 1) * (2 * s - 1) * a[3:]
        Xv = (1 - 3 * s * s + 2 * s**3) * P0 + (3 * s * s - 2 * s**3) * P1 + \
            (s - 2 * s * s + s**3) * T0v + (s**3 - s * s) * T1v
        gapN = max(gapN, np.linalg.norm(Nv - np.array([s, 0, 1 - s])))
        gapX = max(gapX, np.linalg.norm(Xv - s * P1))
    print(f" {eps:7.0e}  {gapN:.3e}          {gapN / eps:.4f}  {gapX:.3e}")
