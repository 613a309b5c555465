#!/usr/bin/python3
"""Shape and continuity of the g2, g1 and biquartic surfaces over a collection of meshes.

For every mesh (default: every OBJ/PLY under corpus/) and every method it runs
`meshspline build MESH --method M -o tmp.mspb` (with a timeout; a failure is recorded as a
refusal with its first error line), then `meshspline check tmp.mspb --mesh MESH --json out.json`,
and prints a markdown table per method and the rates over the collection (issue 16's
acceptance; the measures are defined in docs/measuring-smoothness.md).

Usage: bench/shape_corpus.py [MESH|DIR|GLOB ...] [--methods g2,g1,biquartic] [--binary PATH]
       [--jobs N] [--threads N] [--timeout S] [--max-faces N] [--json OUT]
"""
import argparse
import concurrent.futures
import glob
import importlib.machinery
import importlib.util
import json
import os
import re
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load_corpus_io():
    """scripts/make-corpus as a module, for its OBJ/PLY reader."""
    loader = importlib.machinery.SourceFileLoader(
        "make_corpus", os.path.join(ROOT, "scripts", "make-corpus"))
    module = importlib.util.module_from_spec(importlib.util.spec_from_loader(loader.name, loader))
    loader.exec_module(module)
    return module


corpus_io = load_corpus_io()

DENSE = 0.05  # a mesh is dense when its mean edge length is at most this fraction of D
LIMITS = {  # issue 16's acceptance
    "dev": 0.5, "kh_p99": 10.0, "kh_ratio": 2.0, "energy_ratio": 2.0,
    "g2_rel": 1e-6, "g1_rad": 1e-8, "interp": 1e-12,
}


def mesh_facts(path):
    """Faces, face sizes, closed or open, mean edge length / D (D = bounding-box diagonal)."""
    points, faces = corpus_io.read_mesh(path)
    uses = {}
    for face in faces:
        for k in range(len(face)):
            edge = tuple(sorted((face[k], face[(k + 1) % len(face)])))
            uses[edge] = uses.get(edge, 0) + 1
    edges = np.array(list(uses))
    lengths = np.linalg.norm(points[edges[:, 0]] - points[edges[:, 1]], axis=1)
    used = points[np.unique(edges)]
    diagonal = np.linalg.norm(used.max(axis=0) - used.min(axis=0))
    return {
        "faces": len(faces),
        "quads_only": all(len(face) == 4 for face in faces),
        "closed": all(n == 2 for n in uses.values()),
        "edge_over_d": float(lengths.mean() / diagonal),
    }


def first_error(stderr):
    lines = [line.strip() for line in stderr.splitlines() if line.strip()]
    for line in lines:
        if "error" in line.lower():
            return line
    return lines[0] if lines else "no message"


def warnings(stderr):
    return [line.strip() for line in stderr.splitlines() if "warning" in line.lower()]


def gist(line, mesh):
    """A message without the program's prefix and the mesh's path, to its first clause."""
    line = line.replace("meshspline: error: ", "").replace("meshspline: warning: ", "")
    line = re.sub(r"\S*" + re.escape(mesh) + "(: )?", "", line)
    for stop in ("; ", " ("):
        if stop in line[20:]:
            line = line[:20 + line[20:].index(stop)]
    return line


def run_one(binary, mesh, method, timeout, threads, options=()):
    row = {"mesh": mesh, "method": method}
    with tempfile.TemporaryDirectory() as tmp:
        result, report = os.path.join(tmp, "tmp.mspb"), os.path.join(tmp, "out.json")
        start = time.monotonic()
        try:
            build = subprocess.run(
                [binary, "build", mesh, "--method", method, *options, "-o", result,
                 "--threads", str(threads)],
                capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return {**row, "status": "refused", "reason": f"timeout after {timeout} s"}
        row["build_seconds"] = round(time.monotonic() - start, 2)
        if build.returncode != 0 or not os.path.exists(result):
            return {**row, "status": "refused", "reason": first_error(build.stderr)}
        try:
            check = subprocess.run([binary, "check", result, "--mesh", mesh, "--json", report],
                                   capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return {**row, "status": "check failed", "reason": f"check timeout after {timeout} s"}
        if not os.path.exists(report):
            return {**row, "status": "check failed", "reason": first_error(check.stderr)}
        with open(report) as f:
            full = json.load(f)
    row["report"] = {k: v for k, v in full.items() if not isinstance(v, (dict, list))}
    row["warnings"] = warnings(build.stderr)
    row["status"] = "warns" if row["warnings"] else "ok"
    return row


def largest(report, keys):
    values = [report.get(k) for k in keys]
    values = [v for v in values if v is not None]
    return max(values) if values else None


def measures(row):
    """The figures of one built row that the table and the rates use."""
    r = row["report"]
    return {
        "patches": r.get("patches"),
        "dev": r.get("shape_dev_max"),
        "kh_p99": r.get("shape_kh_p99"),
        "kh_ratio": r.get("shape_kh_p99_vs_subdivision"),
        "energy_ratio": r.get("shape_energy_vs_subdivision"),
        "g1_rad": largest(r, ["g1_max_rad", "vertex_g1_max_rad", "interior_g1_max_rad"]),
        "g2_rel": largest(r, ["g2_max_rel", "vertex_g2_max_rel", "interior_g2_max_rel"]),
        "interp": r.get("interp_pos_max"),
        "singular": r.get("shape_singular_samples"),
    }


def continuity_held(method, m):
    """G2 (g2 only) <= 1e-6 relative, G1 <= 1e-8 rad, interpolation <= 1e-12 D."""
    ok = all(m[k] is not None and m[k] <= LIMITS[k] for k in ("g1_rad", "interp"))
    if method == "g2":
        ok = ok and m["g2_rel"] is not None and m["g2_rel"] <= LIMITS["g2_rel"]
    return ok


def fmt(x, digits=3):
    if x is None:
        return "-"
    if isinstance(x, int):
        return str(x)
    if x != 0 and (abs(x) < 1e-2 or abs(x) >= 1e4):
        return f"{x:.1e}"
    return f"{x:.{digits}g}"


def short_name(path):
    rel = os.path.relpath(path, os.path.join(ROOT, "corpus"))
    return rel if not rel.startswith("..") else path


def status_text(row):
    if row["status"] in ("refused", "check failed"):
        return f"{row['status']}: {gist(row['reason'], row['mesh'])}"
    if row["status"] == "warns":
        return "warns: " + "; ".join(gist(w, row["mesh"]) for w in row["warnings"])
    return "ok"


def table(method, rows):
    out = [f"### {method}", "", "G2 rel max is a limit for g2 only; G1 max over boundaries, "
           "vertices and knot lines.", "",
           "| mesh | faces | closed | edge/D | patches | dev max | kh p99 | kh p99 / subd "
           "| energy / subd | G1 max (rad) | G2 rel max | status |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for row in rows:
        f = row["facts"]
        m = measures(row) if "report" in row else {}
        cells = [row["mesh"], str(f["faces"]), "yes" if f["closed"] else "open",
                 f"{f['edge_over_d']:.3f}", fmt(m.get("patches")), fmt(m.get("dev")),
                 fmt(m.get("kh_p99")), fmt(m.get("kh_ratio")), fmt(m.get("energy_ratio")),
                 fmt(m.get("g1_rad")), fmt(m.get("g2_rel")), status_text(row).replace("|", "/")]
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out)


def rate(count, total):
    return f"{count}/{total}" + (f" ({100 * count / total:.0f}%)" if total else "")


def rates(method, rows):
    built = [r for r in rows if "report" in r]
    ms = {r["mesh"]: measures(r) for r in built}

    def held(key, subset):
        return rate(sum(1 for r in subset if ms[r["mesh"]][key] is not None
                        and ms[r["mesh"]][key] <= LIMITS[key]), len(subset))

    subsets = {
        "all": built,
        "closed": [r for r in built if r["facts"]["closed"]],
        "dense (edge/D <= 0.05)": [r for r in built if r["facts"]["edge_over_d"] <= DENSE],
        "quads only": [r for r in built if r["facts"]["quads_only"]],
    }
    lines = [f"Rates for {method}: built {rate(len(built), len(rows))}, refused "
             f"{len(rows) - len(built)}.", "",
             "| among built | " + " | ".join(subsets) + " |", "|---|---|---|---|---|"]
    for label, key in (("dev max <= 0.5", "dev"), ("kh p99 <= 10", "kh_p99"),
                       ("kh p99 / subdivision <= 2", "kh_ratio"),
                       ("energy / subdivision <= 2", "energy_ratio")):
        lines.append(f"| {label} | " + " | ".join(held(key, s) for s in subsets.values()) + " |")
    cont = "G2 <= 1e-6 rel, " if method == "g2" else ""

    def cont_rate(subset):
        return rate(sum(1 for r in subset if continuity_held(method, ms[r["mesh"]])), len(subset))

    lines.append(f"| continuity ({cont}G1 <= 1e-8 rad, interpolation <= 1e-12 D) | "
                 + " | ".join(cont_rate(s) for s in subsets.values()) + " |")
    return "\n".join(lines)


def print_tables(methods, rows):
    for method in methods:
        mine = [r for r in rows if r["method"] == method]
        print(table(method, mine) + "\n\n" + rates(method, mine) + "\n")


def collect(args_paths):
    paths = args_paths or [os.path.join(ROOT, "corpus")]
    meshes = []
    for p in paths:
        if os.path.isdir(p):
            meshes += glob.glob(os.path.join(p, "**", "*.obj"), recursive=True)
            meshes += glob.glob(os.path.join(p, "**", "*.ply"), recursive=True)
        elif any(c in p for c in "*?["):
            meshes += glob.glob(p, recursive=True)
        else:
            meshes.append(p)
    return sorted(set(os.path.abspath(m) for m in meshes))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("meshes", nargs="*", help="mesh files, folders or globs (default corpus/)")
    parser.add_argument("--methods", default="g2,g1,biquartic")
    parser.add_argument("--binary", default=os.path.join(ROOT, "build", "meshspline"))
    parser.add_argument("--jobs", type=int, default=1, help="builds run at once")
    parser.add_argument("--threads", type=int, default=1, help="threads of each build")
    parser.add_argument("--timeout", type=float, default=600, help="seconds per build or check")
    parser.add_argument("--max-faces", type=int, default=15000, help="skip larger meshes")
    parser.add_argument("--json", help="write all rows to this file")
    parser.add_argument("--build-option", action="append", default=[],
                        help="added to every build (so one that all --methods take), e.g. "
                             "--build-option=--second-cross=least-change (repeatable)")
    parser.add_argument("--tables-from", help="print the tables of a --json file of an earlier run")
    args = parser.parse_args()
    methods = args.methods.split(",")
    if args.tables_from:
        with open(args.tables_from) as f:
            print_tables(methods, json.load(f))
        return
    facts, meshes = {}, []
    for mesh in collect(args.meshes):
        facts[mesh] = mesh_facts(mesh)
        if facts[mesh]["faces"] > args.max_faces:
            print(f"skipped {short_name(mesh)}: {facts[mesh]['faces']} faces", file=sys.stderr)
        else:
            meshes.append(mesh)
    jobs = [(mesh, method) for method in methods for mesh in meshes]
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(run_one, args.binary, mesh, method, args.timeout, args.threads,
                               args.build_option)
                   for mesh, method in jobs]
        rows = []
        for (mesh, method), future in zip(jobs, futures):
            rows.append({**future.result(), "mesh": short_name(mesh), "facts": facts[mesh]})
            print(f"{method} {short_name(mesh)}: {rows[-1]['status']}", file=sys.stderr)
    print_tables(methods, rows)
    if args.json:
        for r in rows:
            if "report" in r:
                r["measures"] = measures(r)
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
