#!/usr/bin/python3
"""Clough-Tocher cross-boundary rules: Theorem 1's (ours) beside scipy's, on the same data.

Theorem 1 (Sharma & Sha 2008) makes the derivative across each macro edge linear along it,
in the direction from P4 to its orthogonal foot on the edge (h = the foot's fraction of the
edge). scipy's _clough_tocher_2d_single uses the same coefficient formula with another h:
the direction from the triangle's centroid to its neighbour's (affine invariant), and the
median (h = 1/2) on hull edges. This script
 1. checks with sympy that the formula with any h reproduces quadratics and gives a cross
    derivative linear along the edge, that a cubic's edge curves are exact, and that no rule
    from the edge's end data (values and gradients) reproduces every cubic;
 2. rebuilds scipy's interpolant with numpy (same Qhull triangulation; it must agree with
    scipy's own values) and compares the rules with exact and with scipy's gradients on the
    benchmark's sites, locating the worst query point;
 3. compares the rules with exact gradients on Renka's six test functions at random sites
    from seeds other than the benchmark's (so nothing is chosen on the benchmark's points).

Usage: bench/bench_clough_tocher_schemes.py   (about 3 minutes)
"""
import os
import sys

import numpy as np
import sympy as sp
from scipy.interpolate import CloughTocher2DInterpolator
from scipy.spatial import Delaunay

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_clough_tocher_scipy import QUERY_SEED, SITE_SEED, franke, uniform_points  # noqa: E402

PIECE = np.array([[19, 16, 17, 5, 13, 8, 1, 4, 9, 2],
                  [19, 17, 18, 8, 14, 11, 2, 7, 12, 3],
                  [19, 18, 16, 11, 15, 5, 3, 10, 6, 1]]) - 1
EXPONENTS = [(3, 0, 0), (2, 1, 0), (2, 0, 1), (1, 2, 0), (1, 1, 1), (1, 0, 2), (0, 3, 0),
             (0, 2, 1), (0, 1, 2), (0, 0, 3)]
MULTINOMIAL = [1, 3, 3, 3, 6, 3, 1, 3, 3, 1]


def theorem1_net(P, F, G, h, dot):
    """c1..c19 of Fig. 1 from corners P[i], values F[i], gradients G[i] and h per edge (Pi, Pi+1)."""
    p4 = (P[0] + P[1] + P[2]) / 3
    c = [None] * 19
    c[0], c[1], c[2] = F
    for i, (toward, centre, back) in enumerate(((3, 4, 5), (6, 7, 8), (9, 10, 11))):
        c[toward] = F[i] + dot(G[i], P[(i + 1) % 3] - P[i]) / 3
        c[centre] = F[i] + dot(G[i], p4 - P[i]) / 3
        c[back] = F[i] + dot(G[i], P[(i + 2) % 3] - P[i]) / 3

    def edge(hi, a_near, b_near, a, a_toward_b, b_toward_a, b):
        return (a_near + b_near + (hi - 1) * a + (2 - 3 * hi) * a_toward_b
                + (3 * hi - 1) * b_toward_a - hi * b) / 2
    c[12] = edge(h[0], c[4], c[7], c[0], c[3], c[8], c[1])
    c[13] = edge(h[1], c[7], c[10], c[1], c[6], c[11], c[2])
    c[14] = edge(h[2], c[10], c[4], c[2], c[9], c[5], c[0])
    c[15] = (c[14] + c[4] + c[12]) / 3
    c[16] = (c[12] + c[7] + c[13]) / 3
    c[17] = (c[13] + c[10] + c[14]) / 3
    c[18] = (c[17] + c[15] + c[16]) / 3
    return c


def symbolic_checks():
    x, y, t = sp.symbols("x y t")
    h = sp.symbols("h0:3")
    a = sp.symbols("a0:10")
    P = [sp.Matrix([0, 0]), sp.Matrix([3, 0]), sp.Matrix([1, 2])]
    dot = lambda g, r: (g.T * r)[0]

    def piece(f, k):
        grad = [sp.Matrix([sp.diff(f, x), sp.diff(f, y)]).subs({x: p[0], y: p[1]}) for p in P]
        c = theorem1_net(P, [f.subs({x: p[0], y: p[1]}) for p in P], grad, h, dot)
        A, B, C = (P[0] + P[1] + P[2]) / 3, P[k], P[(k + 1) % 3]
        lam = sp.Matrix([[A[0], B[0], C[0]], [A[1], B[1], C[1]], [1, 1, 1]]).inv() * sp.Matrix([x, y, 1])
        return sp.expand(sum(MULTINOMIAL[m] * c[PIECE[k][m]] * lam[0]**e[0] * lam[1]**e[1] * lam[2]**e[2]
                             for m, e in enumerate(EXPONENTS)))
    quadratic = a[0] + a[1] * x + a[2] * y + a[3] * x**2 + a[4] * x * y + a[5] * y**2
    print("quadratics reproduced for every h:",
          all(sp.simplify(piece(quadratic, k) - quadratic) == 0 for k in range(3)))
    cubic = quadratic + a[6] * x**3 + a[7] * x**2 * y + a[8] * x * y**2 + a[9] * y**3
    s = piece(cubic, 0)
    w = (P[0] + P[1] + P[2]) / 3 - (P[0] + h[0] * (P[1] - P[0]))
    across = sp.expand((sp.diff(s, x) * w[0] + sp.diff(s, y) * w[1]).subs({x: 3 * t, y: 0}))
    print("derivative along P4 - foot(h) linear along the edge:", sp.degree(sp.Poly(across, t)) <= 1)
    print("a cubic's edge curve is exact:", sp.simplify((s - cubic).subs(y, 0)) == 0)
    error = sp.expand((s - cubic).subs({x: sp.Rational(3, 2), y: sp.Rational(1, 2)}))
    solvable = sp.solve([error.coeff(a[m]) for m in range(6, 10)], h, dict=True)
    print("an h that makes a cubic exact inside:", solvable or "none")
    print("  (f = y x (x - 3) has value and gradient 0 at both ends of edge y = 0, but d/dy = -9/4 "
          "at its middle: no rule from the end data can be exact for both f and 0)")


def h_orthogonal(P):
    p4 = P.mean(axis=1)
    return np.stack([np.einsum("tk,tk->t", p4 - P[:, i], P[:, (i + 1) % 3] - P[:, i])
                     / np.einsum("tk,tk->t", P[:, (i + 1) % 3] - P[:, i], P[:, (i + 1) % 3] - P[:, i])
                     for i in range(3)], axis=1)


def hull_edges(tri):
    return tri.neighbors[:, [2, 0, 1]] < 0  # edge (v_i, v_i+1) is opposite vertex i + 2


def h_scipy(tri, P):
    """Where the line from the centroid to the neighbour's centroid meets each edge; 1/2 on the hull."""
    centroid = tri.points[tri.simplices].mean(axis=1)
    h = np.full(P.shape[:2], 0.5)
    for i in range(3):
        neighbour = tri.neighbors[:, (i + 2) % 3]
        e, w, r = P[:, (i + 1) % 3] - P[:, i], centroid[neighbour] - centroid, centroid - P[:, i]
        det = -e[:, 0] * w[:, 1] + e[:, 1] * w[:, 0]
        h[:, i] = np.where(neighbour >= 0, (-r[:, 0] * w[:, 1] + r[:, 1] * w[:, 0]) / det, 0.5)
    return h


def rules(tri, P):
    orthogonal = h_orthogonal(P)
    return {"Theorem 1 (ours)": orthogonal,
            "Theorem 1, median on hull": np.where(hull_edges(tri), 0.5, orthogonal),
            "scipy's": h_scipy(tri, P)}


def evaluate(tri, sites, values, gradients, h, queries):
    """The interpolant at the queries inside the hull, and which those are."""
    simplex = tri.find_simplex(queries)
    inside = simplex >= 0
    T = tri.transform[simplex[inside]]
    l12 = np.einsum("qij,qj->qi", T[:, :2], queries[inside] - T[:, 2])
    lam = np.column_stack([l12, 1 - l12.sum(axis=1)])
    P, F, G = sites[tri.simplices], values[tri.simplices], gradients[tri.simplices]
    dot = lambda g, r: np.einsum("tk,tk->t", g, r)
    c = np.stack(theorem1_net([P[:, 0], P[:, 1], P[:, 2]], [F[:, 0], F[:, 1], F[:, 2]],
                              [G[:, 0], G[:, 1], G[:, 2]], h.T, dot), axis=1)[simplex[inside]]
    k = np.argmin(np.roll(lam, -2, axis=1), axis=1)  # piece k: vertex k + 2 has the least coordinate
    q = np.arange(len(k))
    m = lam[q, (k + 2) % 3]
    mu = np.stack([3 * m, lam[q, k] - m, lam[q, (k + 1) % 3] - m], axis=1)
    basis = np.array(MULTINOMIAL) * np.prod(mu[:, None, :] ** np.array(EXPONENTS)[None], axis=2)
    return np.sum(c[q[:, None], PIECE[k]] * basis, axis=1), inside


def franke_gradient(x, y):
    e1 = 0.75 * np.exp(-((9 * x - 2)**2 + (9 * y - 2)**2) / 4)
    e2 = 0.75 * np.exp(-(9 * x + 1)**2 / 49 - (9 * y + 1) / 10)
    e3 = 0.5 * np.exp(-((9 * x - 7)**2 + (9 * y - 3)**2) / 4)
    e4 = -0.2 * np.exp(-(9 * x - 4)**2 - (9 * y - 7)**2)
    return np.column_stack([-4.5 * (9 * x - 2) * e1 - 18 * (9 * x + 1) / 49 * e2
                            - 4.5 * (9 * x - 7) * e3 - 18 * (9 * x - 4) * e4,
                            -4.5 * (9 * y - 2) * e1 - 0.9 * e2 - 4.5 * (9 * y - 3) * e3
                            - 18 * (9 * y - 7) * e4])


def figures(result, exact, queries):
    e = np.abs(result - exact)
    inner = (queries.min(axis=1) >= 0.1) & (queries.max(axis=1) <= 0.9)
    return e.max(), np.sqrt(np.mean(e**2)), e[inner].max(), np.argmax(e)


def benchmark_sites():
    queries = uniform_points(QUERY_SEED, 1_000_000)
    for n in (1000, 10000, 100000):
        sites = uniform_points(SITE_SEED, n)
        values = franke(sites[:, 0], sites[:, 1])
        tri = Delaunay(sites)
        scipy_ct = CloughTocher2DInterpolator(tri, values)
        for label, gradients in (("scipy's gradients", scipy_ct.grad[:, 0, :]),
                                 ("exact gradients", franke_gradient(sites[:, 0], sites[:, 1]))):
            scipy_ct.grad[:, 0, :] = gradients
            theirs = scipy_ct(queries)
            for name, h in rules(tri, sites[tri.simplices]).items():
                ours, inside = evaluate(tri, sites, values, gradients, h, queries)
                q = queries[inside]
                worst, rms, inner, at = figures(ours, franke(q[:, 0], q[:, 1]), q)
                check = (f"  (= scipy's own to {np.abs(ours - theirs[inside]).max():.1e})"
                         if name == "scipy's" else "")
                print(f"{n:>6} {label:17} {name:26} max {worst:.4f} RMS {rms:.3e} inner max "
                      f"{inner:.2e}  worst at ({q[at, 0]:.4f}, {q[at, 1]:.6f}){check}")


def renka_functions():
    x, y = sp.symbols("x y")
    half = sp.Rational(1, 2)
    return {
        "F1": sp.Rational(3, 4) * sp.exp(-((9 * x - 2)**2 + (9 * y - 2)**2) / 4)
        + sp.Rational(3, 4) * sp.exp(-(9 * x + 1)**2 / 49 - (9 * y + 1) / 10)
        + half * sp.exp(-((9 * x - 7)**2 + (9 * y - 3)**2) / 4)
        - sp.Rational(1, 5) * sp.exp(-(9 * x - 4)**2 - (9 * y - 7)**2),
        "F2": (sp.tanh(9 * y - 9 * x) + 1) / 9,
        "F3": (sp.Rational(5, 4) + sp.cos(sp.Rational(27, 5) * y)) / (6 * (1 + (3 * x - 1)**2)),
        "F4": sp.exp(-sp.Rational(81, 16) * ((x - half)**2 + (y - half)**2)) / 3,
        "F5": sp.exp(-sp.Rational(81, 4) * ((x - half)**2 + (y - half)**2)) / 3,
        "F6": sp.sqrt(64 - 81 * ((x - half)**2 + (y - half)**2)) / 9 - half,
    }, (x, y)


def other_sites(seeds=(7, 8, 9)):
    functions, (x, y) = renka_functions()
    queries = uniform_points(99, 400_000)
    for n in (1000, 10000, 100000):
        rows = {}
        for seed in seeds:
            sites = uniform_points(seed, n)
            tri = Delaunay(sites)
            for fname, f in functions.items():
                fv = sp.lambdify((x, y), f, "numpy")
                gv = sp.lambdify((x, y), [sp.diff(f, x), sp.diff(f, y)], "numpy")
                values = fv(sites[:, 0], sites[:, 1])
                gradients = np.column_stack(gv(sites[:, 0], sites[:, 1]))
                for name, h in rules(tri, sites[tri.simplices]).items():
                    result, inside = evaluate(tri, sites, values, gradients, h, queries)
                    q = queries[inside]
                    rows.setdefault((fname, name), []).append(figures(result, fv(q[:, 0], q[:, 1]), q)[:3])
        print(f"N = {n}, exact gradients, seeds {seeds}, 4e5 query points: max over the seeds of "
              "max error, RMS, inner max")
        for (fname, name), v in rows.items():
            worst = np.array(v).max(axis=0)
            print(f"  {fname} {name:26} {worst[0]:.3e} {worst[1]:.3e} {worst[2]:.3e}")


if __name__ == "__main__":
    symbolic_checks()
    benchmark_sites()
    other_sites()
