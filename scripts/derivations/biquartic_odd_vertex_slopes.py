#!/usr/bin/python3
"""Why catmark_lefthanded folds: at an interior vertex of odd valence k the corner conditions
of the curve net (curve_net.cpp, make_vertex_consistent; derived in
biquartic_vertex_consistency.py)
  G_a (m_a . t_b) - G_b (m_b . t_a) = (t_a . t_b) (kappa_a - kappa_b)      (unit t, |t| = s)
(G: end cross slope N'(0) . m of an edge normal, m = n x t / |t|; kappa = n . X''(0) / s^2,
the curve's normal curvature) have exactly one solution, and it is the geodesic torsion of
the one second fundamental form II whose normal curvatures along the edge directions are the
curves' kappa:
  G_i = -s_i II(u_i, m_i),   II(u_i, u_i) = kappa_i.
So the slopes are not the method's to choose there: they are set by how consistent the
curves' curvatures are. This script
1. checks the claim numerically (random forms, directions and magnitudes, k = 3, 5, 7);
2. reproduces the slopes the build asks for at vertices 369 (valence 3) and 342 (valence 5)
   of catmark_lefthanded from the curve data measured there (angle of the leaving tangent in
   the vertex's tangent frame, its magnitude s and A = n . X''(0)), and prints the form:
   its principal curvatures against the edge lengths;
3. measures how far the freedom of the tangent magnitudes reaches: the smallest largest
   |G_i| over the magnitudes leaving the vertex (A held), for factors on the Eq. 4.58
   magnitudes in [1/2, 2] and in [1/8, 8]; then the same over the tangent directions (each
   turned in the tangent plane by up to 15 or 30 degrees, in their cyclic order; A does not
   depend on the direction at the vertex, n . t0 = 0), and over both (factor 2, 30 degrees). At vertex 342 the curvatures have both signs
   (a saddle), so the slopes cannot vanish for any magnitudes (zero torsion along three or
   more distinct directions makes every direction principal: an umbilic, all kappa equal).
Run: /usr/bin/python3 scripts/derivations/biquartic_odd_vertex_slopes.py
"""
import numpy as np
from scipy.optimize import minimize

rng = np.random.default_rng(1)
n = np.array([0.0, 0.0, 1.0])


def unit(a):
    return np.array([np.cos(a), np.sin(a), 0.0])


def corner_system(angles, s, kappa):
    """The code's rows (make_vertex_consistent) on the slopes G, corners (i, i + 1)."""
    k = len(angles)
    rows = np.zeros((k, k))
    rhs = np.zeros(k)
    for i in range(k):
        j = (i + 1) % k
        ta, tb = s[i] * unit(angles[i]), s[j] * unit(angles[j])
        la, lb = s[i], s[j]
        rows[i, i] += np.cross(n, ta / la) @ tb / (la * lb)
        rows[i, j] -= np.cross(n, tb / lb) @ ta / (la * lb)
        rhs[i] = ta @ tb / (la * lb) * (kappa[i] - kappa[j])
    return rows, rhs


def form_value(L, M, N, a, b):
    return L * a[0] * b[0] + M * (a[0] * b[1] + a[1] * b[0]) + N * a[1] * b[1]


# 1. the one solution is the torsion of the form through the curvatures
worst = 0.0
for k in (3, 5, 7):
    for _ in range(200):
        angles = np.sort(rng.uniform(0, 2 * np.pi, k))
        if np.min(np.diff(np.r_[angles, angles[0] + 2 * np.pi])) < 0.2:
            continue
        s = rng.uniform(0.2, 2.0, k)
        L, M, N = rng.normal(size=3)
        kappa = np.array([form_value(L, M, N, unit(a), unit(a)) for a in angles])
        torsion = np.array([-si * form_value(L, M, N, unit(a), np.cross(n, unit(a)))
                            for a, si in zip(angles, s)])
        rows, rhs = corner_system(angles, s, kappa)
        assert abs(np.linalg.det(rows)) > 1e-12, "odd valence: the system is regular"
        worst = max(worst, np.abs(np.linalg.solve(rows, rhs) - torsion).max())
print(f"1. odd valence: the one solution is G_i = -s_i II(u_i, m_i); largest difference "
      f"{worst:.1e} over 600 random vertices")
assert worst < 1e-9

# 2. measured on catmark_lefthanded (file normals), after the collinear restart:
#    per leaving edge (angle in the tangent frame, s = |X'(0)|, A = n . X''(0), G built)
measured = {
    369: [(1.651653, 0.03191421, -0.03124070, 4.260297),
          (-2.298014, 0.09397952, -0.06597347, -10.461640),
          (-0.626401, 0.00271897, -0.00210188, 0.226526)],
    342: [(2.362507, 0.06810100, 0.01885186, -5.216383),
          (-1.858720, 0.04380148, -0.01461344, 3.081409),
          (0.114602, 0.06804935, 0.03990643, -4.316857),
          (0.773958, 0.06752300, 0.01836799, 4.683264),
          (1.573915, 0.02203348, -0.03409654, 0.061087)],
}


def slopes(angles, s, a):
    rows, rhs = corner_system(angles, s, a / s**2)
    return np.linalg.solve(rows, rhs)


for v, edges in measured.items():
    angles, s, a, built = (np.array(c) for c in zip(*edges))
    g = slopes(angles, s, a)
    kappa = a / s**2
    # the form through the curvatures (exact at valence 3, least squares above)
    rows = np.array([[np.cos(t)**2, 2 * np.cos(t) * np.sin(t), np.sin(t)**2] for t in angles])
    L, M, N = np.linalg.lstsq(rows, kappa, rcond=None)[0]
    principal = np.linalg.eigvalsh([[L, M], [M, N]])
    print(f"2. vertex {v} (valence {len(edges)}): curvatures kappa = A / s^2 = "
          f"{np.array2string(kappa, precision=1)}; edge lengths (s) "
          f"{np.array2string(s, precision=4)}")
    print(f"   slopes the corners ask for {np.array2string(g, precision=2)} "
          f"(the build's {np.array2string(built, precision=2)}); form's principal "
          f"curvatures {np.array2string(principal, precision=1)}, i.e. radii "
          f"{np.array2string(1 / np.abs(principal), precision=4)} against edges of "
          f"{s.min():.4f} to {s.max():.4f}")
    assert np.abs(g - built).max() < 1e-3 * np.abs(built).max()

    # 3. the reach of the magnitudes (A held: the far ends unchanged)
    for bound in (2.0, 8.0):
        best = np.inf
        for start in (np.zeros(len(edges)), *rng.uniform(-0.6, 0.6, (8, len(edges)))):
            res = minimize(lambda x: np.abs(slopes(angles, s * np.exp(x), a)).max(),
                           start, method="Nelder-Mead",
                           bounds=[(-np.log(bound), np.log(bound))] * len(edges),
                           options={"xatol": 1e-6, "fatol": 1e-8, "maxiter": 4000})
            best = min(best, res.fun)
        print(f"   smallest largest |G| with magnitudes in [1/{bound:g}, {bound:g}] x the "
              f"Eq. 4.58 ones: {best:.3f}")
    for turn in (15.0, 30.0):
        t = np.radians(turn)
        best = np.inf
        for start in (np.zeros(len(edges)), *rng.uniform(-t, t, (8, len(edges)))):
            res = minimize(lambda y: np.abs(slopes(angles + y, s, a)).max(), start,
                           method="Nelder-Mead", bounds=[(-t, t)] * len(edges),
                           options={"xatol": 1e-7, "fatol": 1e-8, "maxiter": 4000})
            best = min(best, res.fun)
        print(f"   smallest largest |G| with directions turned by up to {turn:g} deg: {best:.3f}")
    k = len(edges)
    best = np.inf
    bounds = [(-np.log(2), np.log(2))] * k + [(-np.radians(30), np.radians(30))] * k
    for start in (np.zeros(2 * k), *rng.uniform(-0.5, 0.5, (8, 2 * k))):
        res = minimize(lambda z: np.abs(slopes(angles + z[k:], s * np.exp(z[:k]), a)).max(),
                       start, method="Nelder-Mead", bounds=bounds,
                       options={"xatol": 1e-7, "fatol": 1e-8, "maxiter": 8000})
        best = min(best, res.fun)
    print(f"   ... with both (magnitudes within a factor 2, directions 30 deg): {best:.3f}")
    if np.any(a > 0) and np.any(a < 0):
        print("   the curvatures have both signs: no magnitudes make the slopes vanish")
