#!/usr/bin/python3
"""The second fundamental form behind the vertex conditions of the curve net
(src/biquartic/curve_net.cpp solve_vertex_conditions, second_fundamental_form.hpp).

1. If the normal curvatures of the curves leaving a vertex come from one form II
   (n . X_i''(0) = II(t_i, t_i), t_i = X_i'(0) = s_i u_i), the cross slopes
   G_i = N_i'(0) . m_i = -II(t_i, m_i)  (m_i = n x u_i)
   satisfy every corner condition of biquartic_vertex_consistency.py (N' = -S t makes
   N_a'(0) . t_b = -II(t_a, t_b) symmetric). At odd valence the corner matrix is regular, so
   these are THE slopes: any three curvatures define one form, and inconsistent curves give
   large slopes; tying the form to a fit of the one-ring is what the curve solve adds.
2. The one-ring fit is exact on a sphere of radius R (II = -1/R): the circle through a
   neighbour q tangent to the plane at p has curvature 2 n . d / |d|^2 = -1/R, and the normal
   change n_q - n = d / R has frame part (x, y) / R = -S (x, y).
3. On a circle of radius R with the arc's end tangents, n . X''(0) = s^2 (-1/R) for
   s = R (sqrt(sin^2 phi + 6 (1 - cos phi)) - sin phi) ~ R phi: the magnitude the curvature
   condition picks on a sphere (the chord 2 R sin(phi / 2) is shorter).
Run: /usr/bin/python3 scripts/derivations/biquartic_shape_operator.py
"""
import numpy as np

rng = np.random.default_rng(11)
n = np.array([0, 0, 1.0])

# 1. corner conditions in the code's variables (make_vertex_consistent)
for k in [3, 4, 5, 6]:
    angles = np.sort(rng.uniform(0, 2 * np.pi, k))
    u = [np.array([np.cos(a), np.sin(a), 0]) for a in angles]
    s = rng.uniform(0.5, 2, k)
    S = rng.normal(size=(2, 2))
    S = S + S.T
    II = lambda a, b: a[:2] @ S @ b[:2]
    t = [s[i] * u[i] for i in range(k)]
    m = [np.cross(n, ui) for ui in u]
    K = np.array([II(t[i], t[i]) for i in range(k)])        # n . X''(0)
    G = np.array([-II(t[i], m[i]) for i in range(k)])       # N'(0) . m
    M = np.zeros((k, k))
    rhs = np.zeros(k)
    for c in range(k):
        i, j = c, (c + 1) % k
        la, lb = s[i], s[j]
        M[c, i] += m[i] @ t[j] / (la * lb)
        M[c, j] -= m[j] @ t[i] / (la * lb)
        rhs[c] = t[i] @ t[j] / (la * lb) * (K[i] / la**2 - K[j] / lb**2)
    assert np.abs(M @ G - rhs).max() < 1e-12
    if k % 2 == 1:
        assert np.abs(np.linalg.solve(M, rhs) - G).max() < 1e-10
    print(f"valence {k}: slopes -II(t, m) satisfy the corner conditions"
          + (" and are their only solution" if k % 2 == 1 else ""))

# 2. the one-ring fit on a sphere
R = 1.7
for trial in range(3):
    p = R * n
    ring = []
    for a in np.sort(rng.uniform(0, 2 * np.pi, 5)):
        polar = rng.uniform(0.1, 1.0)
        ring.append(R * np.array([np.sin(polar) * np.cos(a), np.sin(polar) * np.sin(a),
                                  np.cos(polar)]))
    rows, rhs = [], []
    for q in ring:
        d = q - p
        x, y = d[0], d[1]
        planar = x * x + y * y
        rows.append([x * x / planar, 2 * x * y / planar, y * y / planar])
        rhs.append(2 * d @ n / (d @ d))
        change = q / R - n
        L = np.linalg.norm(d)
        rows += [[x / L, y / L, 0], [0, x / L, y / L]]
        rhs += [-change[0] / L, -change[1] / L]
    lmn = np.linalg.lstsq(np.array(rows), np.array(rhs), rcond=None)[0]
    assert np.abs(lmn - [-1 / R, 0, -1 / R]).max() < 1e-12
print("one-ring fit on a sphere: II = -1/R exactly")

# 3. magnitude on a circle
for phi in [0.1, 0.5, 1.2]:
    sa = R * (np.sqrt(np.sin(phi)**2 + 6 * (1 - np.cos(phi))) - np.sin(phi))
    p0, p1 = R * np.array([1, 0]), R * np.array([np.cos(phi), np.sin(phi)])
    t0, t1 = sa * np.array([0, 1]), sa * np.array([-np.sin(phi), np.cos(phi)])
    x2 = 6 * (p1 - p0) - 4 * t0 - 2 * t1                      # X''(0) of the Hermite cubic
    assert abs(np.array([1, 0]) @ x2 - sa**2 * (-1 / R)) < 1e-12
    print(f"phi {phi}: s / (R phi) = {sa / (R * phi):.4f}, chord / (R phi) = "
          f"{2 * np.sin(phi / 2) / phi:.4f}")
