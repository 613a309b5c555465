#!/usr/bin/env python3
"""Derivation (documentation, not a build step) of the compatibility systems of seed 000,
Sec. 6.5-6.6 and Appendices C-D, used by src/coons/edge_end_conditions.cpp.

Setting (Sec. 6, vertex at u = 1 of every edge): for the corner of sector i, between edge i and
edge j = i+1, edge i carries the upper patch (R_i = r_i I_i' + s_i T_i, G_i = r_i^2 I_i'' +
2 r_i s_i T_i' + s_i^2 E_i + c_i I_i' + d_i T_i) and edge j the lower one (L_j = p_j I_j' + q_j T_j,
F_j = p_j^2 I_j'' + 2 p_j q_j T_j' + q_j^2 E_j + a_j I_j' + b_j T_j). The corner conditions are
  6.5:  R_i'' + F_j' = 0  and  G_i' + L_j'' = 0,     6.6:  G_i'' = F_j''.
Vectors only ever multiply scalars, so each vector curve is a scalar function symbol here.

1. Expands 6.5 and 6.6 by the product rule, separates the unknowns (T'', E', a', b', c', d' in
   6.5; E'', a'', b'', c'', d'' in 6.6) and checks the result against the expressions A_i, B_i,
   K_i written out below. Findings:
     - Appendix C prints B_i as a verbatim copy of A_i. The correct B_i is B_CORRECT below.
     - Appendix D's K_i ends with -2(s_i' s_i' - s_i s_i'') E_i; the product rule gives
       -2(s_i'^2 + s_i s_i'') E_i. Its term "(4 p_j' q_j T_j'' + b_j + 4 p_j q_j') T_j''" is a
       typesetting slip for (4 p_j' q_j + 4 p_j q_j' + b_j) T_j''; "p_j^2 I_j" is p_j^2 I_j''''.
2. The normal-component systems (T'' and E' normal, as in Sec. 6.5) and the 6.6 system, with
   T_i(1) = [[N x V_i]] unit: q_i = V_{i-1} . T_i = -|V_{i-1}| sin(theta_{i-1}) and
   s_i = V_{i+1} . T_i = |V_{i+1}| sin(theta_i), theta_i the angle of sector i.
     - 6.6: the cyclic matrix s_i^2 on the diagonal, -q_{i+1}^2 beside it, has determinant
       prod s_i^2 - prod q_i^2 = 0 for EVERY vertex (shown symbolically below): rank n-1, not
       the full rank the paper claims. Its left null vector w (w_m = w_{m-1} q_m^2 / s_m^2) gives
       the solvability condition sum_i w_i K~_i = 0.
     - 6.5: the 2n x 2n normal system is singular for valence 3 (any tangents) and for the
       regular (equal-angle) stars of valence 4 (rank 2n-2) and 6, regular on the irregular
       sample stars printed below (exact rational arithmetic). The C++ tests find more: any
       valence-4 star with a collinear pair of opposite tangents has rank 2n-2, and with one
       such pair only it is inconsistent for arbitrary far-end data
       (tests/coons/edge_end_conditions_test.cpp).

Run with /usr/bin/python3 (needs python3-sympy).
"""
import random

import sympy as sp

u = sp.symbols("u")
F = sp.Function
pj, qj, aj, bj, Ij, Tj, Ej = (F(n)(u) for n in ("p_j", "q_j", "a_j", "b_j", "I_j", "T_j", "E_j"))
ri, si, ci, di, Ii, Ti, Ei = (F(n)(u) for n in ("r_i", "s_i", "c_i", "d_i", "I_i", "T_i", "E_i"))


def D(f, k=1):
    return sp.diff(f, u, k)


R_i = ri * D(Ii) + si * Ti
G_i = ri**2 * D(Ii, 2) + 2 * ri * si * D(Ti) + si**2 * Ei + ci * D(Ii) + di * Ti
L_j = pj * D(Ij) + qj * Tj
F_j = pj**2 * D(Ij, 2) + 2 * pj * qj * D(Tj) + qj**2 * Ej + aj * D(Ij) + bj * Tj


def without(expr, unknowns):
    """expr with the unknown derivative terms set to zero."""
    expr = sp.expand(expr)
    return sp.expand(expr.subs({x: 0 for x in unknowns}))


unknowns_65 = [D(Ti, 2), D(Tj, 2), D(Ej), D(Ei), D(aj), D(bj), D(ci), D(di)]
eq_a = R_i.diff(u, 2) + F_j.diff(u)
eq_b = G_i.diff(u) + L_j.diff(u, 2)
A_CORRECT = -((2 * pj * D(pj) + aj) * D(Ij, 2) + 2 * D(ri) * D(Ii, 2)
              + (2 * D(pj) * qj + 2 * pj * D(qj) + bj) * D(Tj) + 2 * D(si) * D(Ti)
              + 2 * qj * D(qj) * Ej + pj**2 * D(Ij, 3) + ri * D(Ii, 3) + D(ri, 2) * D(Ii)
              + D(si, 2) * Ti)
B_CORRECT = -((2 * ri * D(ri) + ci) * D(Ii, 2) + 2 * D(pj) * D(Ij, 2)
              + (2 * D(ri) * si + 2 * ri * D(si) + di) * D(Ti) + 2 * D(qj) * D(Tj)
              + 2 * si * D(si) * Ei + ri**2 * D(Ii, 3) + pj * D(Ij, 3) + D(pj, 2) * D(Ij)
              + D(qj, 2) * Tj)
B_PRINTED = A_CORRECT  # Appendix C prints the same expression twice
lhs_a = 2 * pj * qj * D(Tj, 2) + si * D(Ti, 2) + qj**2 * D(Ej) + D(aj) * D(Ij) + D(bj) * Tj
lhs_b = 2 * ri * si * D(Ti, 2) + qj * D(Tj, 2) + si**2 * D(Ei) + D(ci) * D(Ii) + D(di) * Ti
print("6.5 A_i (Appendix C) correct:", sp.expand(eq_a - (lhs_a - A_CORRECT)) == 0)
print("6.5 B_i corrected form correct:", sp.expand(eq_b - (lhs_b - B_CORRECT)) == 0)
print("6.5 B_i as printed correct:", sp.expand(eq_b - (lhs_b - B_PRINTED)) == 0)
assert without(eq_a, unknowns_65) == sp.expand(-A_CORRECT)

unknowns_66 = [D(Ei, 2), D(Ej, 2), D(aj, 2), D(bj, 2), D(ci, 2), D(di, 2)]
eq_k = G_i.diff(u, 2) - F_j.diff(u, 2)
K_CORRECT = (2 * (D(pj)**2 + pj * D(pj, 2) + D(aj)) * D(Ij, 2) + (4 * pj * D(pj) + aj) * D(Ij, 3)
             + pj**2 * D(Ij, 4)
             + 2 * (D(pj, 2) * qj + 2 * D(pj) * D(qj) + pj * D(qj, 2) + D(bj)) * D(Tj)
             + (4 * D(pj) * qj + 4 * pj * D(qj) + bj) * D(Tj, 2) + 2 * pj * qj * D(Tj, 3)
             + 4 * qj * D(qj) * D(Ej) + 2 * (D(qj)**2 + qj * D(qj, 2)) * Ej
             - 2 * (D(ri)**2 + ri * D(ri, 2) + D(ci)) * D(Ii, 2) - (4 * ri * D(ri) + ci) * D(Ii, 3)
             - ri**2 * D(Ii, 4)
             - 2 * (D(ri, 2) * si + 2 * D(ri) * D(si) + ri * D(si, 2) + D(di)) * D(Ti)
             - (4 * D(ri) * si + 4 * ri * D(si) + di) * D(Ti, 2) - 2 * ri * si * D(Ti, 3)
             - 4 * si * D(si) * D(Ei))
K_TAIL_CORRECT = -2 * (D(si)**2 + si * D(si, 2)) * Ei
K_TAIL_PRINTED = -2 * (D(si) * D(si) - si * D(si, 2)) * Ei
lhs_k = si**2 * D(Ei, 2) - qj**2 * D(Ej, 2) + D(ci, 2) * D(Ii) + D(di, 2) * Ti \
    - D(aj, 2) * D(Ij) - D(bj, 2) * Tj
print("6.6 K_i with corrected last term:",
      sp.expand(eq_k - (lhs_k - (K_CORRECT + K_TAIL_CORRECT))) == 0)
print("6.6 K_i as printed (last term):",
      sp.expand(eq_k - (lhs_k - (K_CORRECT + K_TAIL_PRINTED))) == 0)

# 2. Regularity of the systems.
n_symbols = 6
lengths = sp.symbols(f"l0:{n_symbols}", positive=True)
angles = sp.symbols(f"theta0:{n_symbols}", positive=True)
for n in range(3, n_symbols + 1):
    q = [-lengths[(i - 1) % n] * sp.sin(angles[(i - 1) % n]) for i in range(n)]
    s = [lengths[(i + 1) % n] * sp.sin(angles[i]) for i in range(n)]
    m = sp.zeros(n, n)
    for i in range(n):
        m[i, i] += s[i]**2
        m[i, (i + 1) % n] -= q[(i + 1) % n]**2
    print(f"6.6 determinant, valence {n}:", sp.simplify(m.det()))


def star(n, regular, rng):
    """Tangent lengths and sector angles (exact rationals, angles as multiples of 2 pi / n)."""
    if regular:
        return [sp.Integer(1)] * n, [2 * sp.pi / n] * n
    weights = [sp.Rational(rng.randint(8, 12), 10) for _ in range(n)]
    total = sum(weights)
    return ([sp.Rational(rng.randint(5, 20), 10) for _ in range(n)],
            [2 * sp.pi * w / total for w in weights])


def normal_system_65(n, lengths, angles):
    direction = [sum(angles[:i]) for i in range(n)]
    V = [sp.Matrix([lengths[i] * sp.cos(direction[i]), lengths[i] * sp.sin(direction[i])])
         for i in range(n)]
    p, q, r, s = [], [], [], []
    for i in range(n):
        along = -V[i]
        across = sp.Matrix([-V[i][1], V[i][0]]) / lengths[i]
        basis = sp.Matrix.hstack(along, across)
        pq = basis.solve(V[(i - 1) % n])
        rs = basis.solve(V[(i + 1) % n])
        p.append(pq[0]); q.append(pq[1]); r.append(rs[0]); s.append(rs[1])
    m = sp.zeros(2 * n, 2 * n)
    for i in range(n):
        j = (i + 1) % n
        m[2 * i, i] += s[i]
        m[2 * i, j] += 2 * p[j] * q[j]
        m[2 * i, n + j] += q[j]**2
        m[2 * i + 1, i] += 2 * r[i] * s[i]
        m[2 * i + 1, n + i] += s[i]**2
        m[2 * i + 1, j] += q[j]
    return m


rng = random.Random(5)
for n in range(3, 9):
    for regular in (True, False):
        m = normal_system_65(n, *star(n, regular, rng))
        rank = m.evalf(60).rank(iszerofunc=lambda x: abs(x) < 1e-40)
        print(f"6.5 normal system, valence {n}, {'regular' if regular else 'irregular'} star: "
              f"rank {rank} of {2 * n}")
