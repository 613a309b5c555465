#!/usr/bin/python3
"""Seed 001 Sec. 3.2.1, the G1 conditions (2.5)/(3.53) at a patch corner, and why the curve net
needs vertex-consistent normals (src/biquartic/curve_net.hpp).

Along side v = 0 the patch must satisfy p(u) = N_s(u) . X_v(u, 0) = 0, along side u = 0
q(v) = N_w(v) . X_u(0, v) = 0. Differentiating at the corner (0, 0):
  p'(0) = N_s'(0) . X_v(0,0) + n . X_uv(0,0),   q'(0) = N_w'(0) . X_u(0,0) + n . X_uv(0,0)
so both fix n . X_uv and G1 needs  N_s'(0) . t_w = N_w'(0) . t_s  (symmetry of the second
fundamental form). This script checks it symbolically on the biquartic of Sec. 3.2 (vertex +
mid-edge + bubble parts), then derives the corner condition in the code's variables
(tangential N' = -K/|t| t^ + G m) and the cyclic system
  sin(theta_c) (G_a + G_b) = cos(theta_c) (kappa_a - kappa_b)
whose alternating sum gives the vertex enclosure constraint for even valence:
  sum_c (-1)^c cot(theta_c) (kappa_a - kappa_b) = 0,
and shows numerically that for even k the matrix is singular (rank k - 1) with the
alternating left null vector l_c = (-1)^c / sin(theta_c).
Run: /usr/bin/python3 scripts/derivations/biquartic_vertex_consistency.py
"""
import numpy as np
import sympy as sp

u, v = sp.symbols('u v')
H0, H1 = 1 - 3 * u**2 + 2 * u**3, 3 * u**2 - 2 * u**3
T0, T1 = u - 2 * u**2 + u**3, u**3 - u**2
B = u**2 * (1 - u)**2
f = [H0, H1, T0, T1, B]
g = [e.subs(u, v) for e in f]
C = [[sp.Matrix(sp.symbols(f'c{i}{j}_0:3')) for j in range(5)] for i in range(5)]
X = sp.zeros(3, 1)
for i in range(5):
    for j in range(5):
        X += f[i] * g[j] * C[i][j]
Xu, Xv = X.diff(u), X.diff(v)
# CBDs: X_v(u,0) uses only c_i2, X_u(0,v) only c_2j
for i in range(5):
    for j in range(5):
        if j != 2:
            assert all(sp.expand(Xv.subs(v, 0).diff(s)).is_zero_matrix for s in C[i][j])
        if i != 2:
            assert all(sp.expand(Xu.subs(u, 0).diff(s)).is_zero_matrix for s in C[i][j])
print("CBD along v = 0 is sum_i c_i2 f_i(u); along u = 0 sum_j c_2j f_j(v): ok")

n = sp.Matrix(sp.symbols('n_0:3'))
a = sp.Matrix(sp.symbols('a_0:3'))   # N_s'(0)
b = sp.Matrix(sp.symbols('b_0:3'))   # N_w'(0)
Ns = n + u * a                       # first-order jet of the edge normals at the corner
Nw = n + v * b
p1 = sp.diff(Ns.dot(Xv.subs(v, 0)), u).subs(u, 0)
q1 = sp.diff(Nw.dot(Xu.subs(u, 0)), v).subs(v, 0)
twist = C[2][2]
assert sp.simplify(p1 - (a.dot(C[0][2]) + n.dot(twist))) == 0
assert sp.simplify(q1 - (b.dot(C[2][0]) + n.dot(twist))) == 0
print("p'(0) = N_s'(0).t_w + n.X_uv and q'(0) = N_w'(0).t_s + n.X_uv: ok")

# The corner condition in the code's variables, and the cyclic system at a vertex.
rng = np.random.default_rng(5)
for k in [3, 4, 5, 6]:
    angles = np.sort(rng.uniform(0, 2 * np.pi, k))
    t = [np.array([np.cos(x), np.sin(x), 0]) for x in angles]   # unit tangents, n = z
    nz = np.array([0, 0, 1.])
    m = [np.cross(nz, ti) for ti in t]
    M = np.zeros((k, k))
    for c in range(k):
        i, j = c, (c + 1) % k
        M[c, i] += m[i].dot(t[j])
        M[c, j] -= m[j].dot(t[i])
    rank = np.linalg.matrix_rank(M, 1e-12)
    sines = np.array([np.cross(t[c], t[(c + 1) % k]).dot(nz) for c in range(k)])
    if k % 2 == 0:
        ell = np.array([(-1)**c / sines[c] for c in range(k)])
        assert np.abs(ell @ M).max() < 1e-12
    print(f"valence {k}: corner matrix rank {rank}" +
          (" (even: alternating left null vector, enclosure constraint needed)" if k % 2 == 0 else ""))

# Valence 4 with opposite tangents collinear (curve_net.cpp, make_opposite_tangents_collinear):
# theta_0 + theta_1 = pi, so cot theta_1 = -cot theta_0 and the alternating sum telescopes; the
# corner system is consistent for any normal curvatures kappa.
for trial in range(5):
    a, b = rng.uniform(0.3, 2.8), rng.uniform(0, 2 * np.pi)
    angles = [b, b + a, b + np.pi, b + a + np.pi]
    t = [np.array([np.cos(x), np.sin(x), 0]) for x in angles]
    nz = np.array([0, 0, 1.])
    m = [np.cross(nz, ti) for ti in t]
    kappa = rng.normal(size=4)
    M = np.zeros((4, 4))
    rhs = np.zeros(4)
    for c in range(4):
        i, j = c, (c + 1) % 4
        M[c, i] += m[i].dot(t[j])
        M[c, j] -= m[j].dot(t[i])
        rhs[c] = t[i].dot(t[j]) * (kappa[i] - kappa[j])
    g = np.linalg.lstsq(M, rhs, rcond=None)[0]
    assert np.abs(M @ g - rhs).max() < 1e-12
    cots = [t[c].dot(t[(c + 1) % 4]) / np.cross(t[c], t[(c + 1) % 4]).dot(nz) for c in range(4)]
    assert abs(sum((-1)**c * cots[c] * (kappa[c] - kappa[(c + 1) % 4]) for c in range(4))) < 1e-12
print("valence 4, opposite tangents collinear: enclosure sum 0 and corner system consistent "
      "for random curvatures: ok")
