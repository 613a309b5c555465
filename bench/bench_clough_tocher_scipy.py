#!/usr/bin/python3
"""Clough-Tocher on Franke's function: scipy's CloughTocher2DInterpolator beside ours.

Both sides use the same sites and query points (splitmix64 with the seeds of
bench_clough_tocher.cpp): N = 1e3, 1e4, 1e5 sites, 1e6 query points. scipy evaluates values
only (it has no derivatives, scipy/scipy#19164); ours evaluates value and gradient. Errors are
over the query points inside the convex hull (scipy: not NaN; ours: located), and over those in
[0.1, 0.9]^2 ("inner", away from the slivers along the hull). "hull edges" is the max error at
65 evenly spaced points of every edge of the convex hull: on an edge, scipy's interpolant and ours
are both the cubic Hermite curve of the end values and edge derivatives, and along the long hull
edges of the slivers this is where the error is largest (random query points come within 1e-6 of
such an edge or not, so the max over them varies with luck, not with the scheme).

Times: scipy's interpolator is single-threaded; ours runs on 1 thread and on 2 (oneTBB: the
gradients, coefficients and energy; CGAL's Delaunay stays sequential). scipy and our 1-thread
runs are timed in CPU time, so that other jobs on the machine do not count; our 2-thread runs in
wall time (CPU time would add up both threads, and other jobs do count). The same statistic
everywhere: the fastest of 5 repetitions, each the mean over as many runs as fill about 0.2 s
(Google Benchmark's own repetitions on our side), in 3 rounds that alternate between scipy and
ours so that both meet the same load on a shared machine; evaluation: the fastest of 3 single runs
(1 for scipy at N = 1e5, which takes a minute). scipy's build is its constructor (Qhull's
Delaunay and the global gradient estimate); ours is all that `build --method ct` does
(Delaunay, gradients, the 19 coefficients of every triangle, the thin-plate energy); "tri+gr"
is ours without the coefficients and the energy: the work scipy's constructor does (scipy
computes the coefficients of a triangle at every point evaluated in it). The last rows
("exact") are ours with F1's exact gradients at the sites: the error the triangulation leaves.
The load average is printed before and after.

Usage: bench/bench_clough_tocher_scipy.py BUILD_DIR/meshspline_bench
"""
import json
import os
import subprocess
import sys
import time

import numpy as np
from scipy.interpolate import CloughTocher2DInterpolator

SITE_SEED = 20260101
QUERY_SEED = 20260102
QUERIES = 1_000_000


def uniform_points(seed, n):
    with np.errstate(over="ignore"):
        k = np.arange(1, 2 * n + 1, dtype=np.uint64)
        z = np.uint64(seed) + k * np.uint64(0x9E3779B97F4A7C15)
        z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
        z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
        z = z ^ (z >> np.uint64(31))
    u = (z >> np.uint64(11)).astype(np.float64) * 2.0**-53
    return u.reshape(n, 2)


def franke(x, y):
    return (0.75 * np.exp(-((9 * x - 2) ** 2 + (9 * y - 2) ** 2) / 4)
            + 0.75 * np.exp(-((9 * x + 1) ** 2) / 49 - (9 * y + 1) / 10)
            + 0.5 * np.exp(-((9 * x - 7) ** 2 + (9 * y - 3) ** 2) / 4)
            - 0.2 * np.exp(-((9 * x - 4) ** 2) - (9 * y - 7) ** 2))


def best_of(runs, f):
    best, result = float("inf"), None
    for _ in range(runs):
        start = time.process_time()
        result = f()
        best = min(best, time.process_time() - start)
    return best, result


def best_mean(f, repetitions=5, fill=0.2):
    """The fastest of `repetitions` means, each over as many runs of f as fill `fill` s."""
    once, _ = best_of(1, f)
    runs = max(1, int(fill / max(once, 1e-9)))
    best = float("inf")
    for _ in range(repetitions):
        start = time.process_time()
        for _ in range(runs):
            f()
        best = min(best, (time.process_time() - start) / runs)
    return best


def error_figures(result, exact, queries):
    inside = ~np.isnan(result)
    error = np.abs(result[inside] - exact[inside])
    q = queries[inside]
    inner = (q.min(axis=1) >= 0.1) & (q.max(axis=1) <= 0.9)
    return (error.max(), np.sqrt(np.mean(error**2)), error[inner].max(),
            np.sqrt(np.mean(error[inner]**2)), int(inside.sum()))


SIZES = (1000, 10000, 100000)
ROUNDS = 3  # build timings alternate between the two sides, so both see the same machine load


def sites_and_values(n):
    sites = uniform_points(SITE_SEED, n)
    return sites, franke(sites[:, 0], sites[:, 1])


def scipy_builds():
    """N -> the fastest mean build time of scipy's constructor."""
    data = {n: sites_and_values(n) for n in SIZES}
    return {n: best_mean(lambda: CloughTocher2DInterpolator(*data[n])) for n in SIZES}


def hull_edge_max_error(interpolator):
    """Max |s - F1| at 65 points of every hull edge, s there being the cubic Hermite curve of
    the end values and of the gradients along the edge (what _clough_tocher_2d_single gives on
    an edge: its boundary coefficients are f1, f1 + df12 / 3, f2 - df21 / 3... in Bezier form)."""
    points, grad = interpolator.points, interpolator.grad[:, 0, :]
    values = interpolator.values[:, 0]
    a, b = interpolator.tri.convex_hull[:, 0], interpolator.tri.convex_hull[:, 1]
    e = points[b] - points[a]
    c0, c3 = values[a], values[b]
    c1 = c0 + np.einsum("ij,ij->i", grad[a], e) / 3
    c2 = c3 - np.einsum("ij,ij->i", grad[b], e) / 3
    t = np.linspace(0.0, 1.0, 65)[None, :]
    s = ((1 - t)**3 * c0[:, None] + 3 * (1 - t)**2 * t * c1[:, None] +
         3 * (1 - t) * t**2 * c2[:, None] + t**3 * c3[:, None])
    x = points[a][:, None, :] + t[:, :, None] * e[:, None, :]
    return np.abs(s - franke(x[..., 0], x[..., 1])).max()


def scipy_evaluation(n, queries, exact):
    interpolator = CloughTocher2DInterpolator(*sites_and_values(n))
    evaluate, result = best_of(3 if n <= 10000 else 1, lambda: interpolator(queries))
    return (evaluate,) + error_figures(result, exact, queries) + (hull_edge_max_error(interpolator),)


def run_json(bench, pattern, repetitions):
    out = subprocess.run([bench, f"--benchmark_filter={pattern}", "--benchmark_format=json",
                          f"--benchmark_repetitions={repetitions}", "--benchmark_min_time=0.2"],
                         check=True, capture_output=True, text=True).stdout
    return [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]


SCALE = {"ms": 1e-3, "us": 1e-6, "ns": 1e-9, "s": 1.0}


def seconds(b):
    """A record's time: wall time for the runs marked real_time (ours on 2 threads), else CPU."""
    t = b["real_time"] if b["run_name"].endswith("/real_time") else b["cpu_time"]
    return t * SCALE[b["time_unit"]]


def ours(bench, pattern, repetitions, rows):
    """Adds to rows: (kind, N) -> the fastest repetition's record."""
    for b in run_json(bench, pattern, repetitions):
        parts = b["run_name"].split("/")
        key = ("/".join([parts[0]] + parts[2:]), int(parts[1]))
        if key not in rows or seconds(b) < seconds(rows[key]):
            rows[key] = b


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    bench = sys.argv[1]
    load_before = os.getloadavg()
    queries = uniform_points(QUERY_SEED, QUERIES)
    exact = franke(queries[:, 0], queries[:, 1])
    builds, mine = {n: float("inf") for n in SIZES}, {}
    for _ in range(ROUNDS):
        for n, t in scipy_builds().items():
            builds[n] = min(builds[n], t)
        ours(bench, "CloughTocherBuild|CloughTocherDelaunayAndGradients", 5, mine)
    theirs = {n: (builds[n],) + scipy_evaluation(n, queries, exact) for n in SIZES}
    ours(bench, "CloughTocherEvaluate", 3, mine)
    ours(bench, "CloughTocherExactGradients", 1, mine)
    print("scipy: CPU seconds, 1 thread; ours: CPU seconds on 1 thread (1t), wall seconds on 2 (2t)")
    print("load average (1, 5, 15 min) before: " + ", ".join(f"{x:.2f}" for x in load_before) +
          "; after: " + ", ".join(f"{x:.2f}" for x in os.getloadavg()))
    print(f"{'N':>7} | {'':9} | {'build s':>9} | {'eval 1e6 s':>10} | {'max error':>10} | "
          f"{'RMS error':>10} | {'inner max':>10} | {'inner RMS':>10} | {'hull edges':>10} | inside")
    for n, (build, evaluate, max_error, rms, inner_max, inner_rms, inside, hull) in theirs.items():
        print(f"{n:>7} | scipy     | {build:9.4f} | {evaluate:10.4f} | {max_error:10.3e} | {rms:10.3e} | "
              f"{inner_max:10.3e} | {inner_rms:10.3e} | {hull:10.3e} | {inside}")
        e = mine[("BM_CloughTocherEvaluate", n)]
        oe = seconds(e)
        for threads, suffix in (("1t", "/1"), ("2t", "/2/real_time")):
            ob = seconds(mine[("BM_CloughTocherBuild" + suffix, n)])
            og = seconds(mine[("BM_CloughTocherDelaunayAndGradients" + suffix, n)])
            if threads == "1t":
                print(f"{n:>7} | ours   1t | {ob:9.4f} | {oe:10.4f} | {e['max_error']:10.3e} | "
                      f"{e['rms_error']:10.3e} | {e['inner_max_error']:10.3e} | "
                      f"{e['inner_rms_error']:10.3e} | {e['hull_edge_max_error']:10.3e} | "
                      f"{int(e['inside'])}"
                      f"   (speed-up build {build / ob:.2f}x, eval {evaluate / oe:.1f}x)")
            else:
                print(f"{n:>7} | ours   2t | {ob:9.4f} | {'':10} | {'':10} | {'':10} | {'':10} | "
                      f"{'':10} | {'':10} |          (speed-up build {build / ob:.2f}x)")
            print(f"{n:>7} | tri+gr {threads} | {og:9.4f} | {'':10} | {'':10} | {'':10} | {'':10} | "
                  f"{'':10} | {'':10} |          (speed-up {build / og:.2f}x)")
    for n in theirs:
        x = mine[("BM_CloughTocherExactGradients/iterations:1", n)]
        print(f"{n:>7} | exact     | {'':9} | {'':10} | {x['max_error']:10.3e} | {x['rms_error']:10.3e} | "
              f"{x['inner_max_error']:10.3e} | {x['inner_rms_error']:10.3e} | "
              f"{x['hull_edge_max_error']:10.3e} | {int(x['inside'])}")


if __name__ == "__main__":
    main()
