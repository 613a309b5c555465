#!/usr/bin/env python3
"""Derivation (documentation, not a build step) of the constants in
src/spline/appendix_e.hpp and src/spline/hermite.cpp.

1. Seed 000, Appendix E, operator BSpline(v0, d0, e0, v1, d1, e1): the cubic B-spline with knots
   {0,0,0,0,1/3,2/3,1,1,1,1} and control points v0, v0 + d0/9, v0 + d0/3 + e0/27,
   v1 + d1/3 + e1/27, v1 + d1/9, v1. Prints its end jets: c''(1) comes out as e1 (the paper
   prints "c''(1) = d1", a typo) and c'(1) = -d1 (in-direction tangent at the far end).
2. Operator Bezier(v0, d0, v1, d1): cubic Bezier v0, v0 + d0/3, v1 + d1/3, v1; b'(1) = -d1.
3. Quintic Hermite basis H0..H5 on [0, 1] (value, first, second derivative at 0, then at 1):
   monomial and degree-5 Bernstein coefficients.

Run with /usr/bin/python3 (needs python3-sympy).
"""
import sympy as sp

t = sp.symbols("t")


def basis_piece(i, p, knots, span):
    """Polynomial piece of the B-spline basis N_{i,p} on [knots[span], knots[span+1])."""
    if p == 0:
        return sp.Integer(1 if i == span else 0)
    out = sp.Integer(0)
    if knots[i + p] != knots[i]:
        out += (t - knots[i]) / (knots[i + p] - knots[i]) * basis_piece(i, p - 1, knots, span)
    if knots[i + p + 1] != knots[i + 1]:
        out += (knots[i + p + 1] - t) / (knots[i + p + 1] - knots[i + 1]) * basis_piece(
            i + 1, p - 1, knots, span)
    return sp.expand(out)


def jets(poly, at):
    return [sp.simplify(sp.diff(poly, t, k).subs(t, at)) for k in range(3)]


v0, d0, e0, v1, d1, e1 = sp.symbols("v0 d0 e0 v1 d1 e1")
third = sp.Rational(1, 3)
knots = [0, 0, 0, 0, third, 2 * third, 1, 1, 1, 1]
c = [v0, v0 + d0 / 9, v0 + d0 / 3 + e0 / 27, v1 + d1 / 3 + e1 / 27, v1 + d1 / 9, v1]
first_span = sum(c[i] * basis_piece(i, 3, knots, 3) for i in range(6))
last_span = sum(c[i] * basis_piece(i, 3, knots, 5) for i in range(6))
print("BSpline: c, c', c'' at 0:", jets(first_span, 0))
print("BSpline: c, c', c'' at 1:", jets(last_span, 1))

b = [v0, v0 + d0 / 3, v1 + d1 / 3, v1]
bezier = sp.expand(sum(b[i] * sp.binomial(3, i) * t**i * (1 - t) ** (3 - i) for i in range(4)))
print("Bezier: b, b' at 0:", jets(bezier, 0)[:2], " at 1:", jets(bezier, 1)[:2])

a = sp.symbols("a0:6")
general = sum(a[i] * t**i for i in range(6))
conditions = jets(general, 0) + jets(general, 1)
bernstein = [sp.binomial(5, i) * t**i * (1 - t) ** (5 - i) for i in range(6)]
beta = sp.symbols("b0:6")
for k in range(6):
    solution = sp.solve([conditions[j] - (1 if j == k else 0) for j in range(6)], a)
    hermite = sp.expand(general.subs(solution))
    in_bernstein = sum(beta[i] * bernstein[i] for i in range(6)) - hermite
    bern = sp.solve(sp.Poly(sp.expand(in_bernstein), t).all_coeffs(), beta)
    print(f"H{k}: monomial", [hermite.coeff(t, i) for i in range(6)],
          " Bernstein", [bern[beta[i]] for i in range(6)])
