"""Build, check and write many meshes on a Dask cluster.

    python3 -m meshspline.batch INPUTS... --method g2 --out DIR [--scheduler tcp://host:port]

Each input mesh is one task: read, build, check (the figures of `meshspline check --json
--mesh`), write DIR/NAME.FORMAT. Its record (the figures, or the refusal with the library's
message, the warnings, the seconds each step took) is written to DIR/NAME.record.json as soon
as the task ends, and DIR/summary.json and DIR/summary.csv hold one row per input when all
have ended. A refused or failed mesh never loses the others' results. A rerun skips every mesh
whose record says it was built or refused from the same input bytes with the same options;
failed ones (the task broke, or its output could not be written) are tried again. Records and
outputs are the same run to run, but for the seconds.

Without --scheduler a LocalCluster of --workers processes (one thread each, on the loopback
interface) runs the tasks; with it, the workers of that scheduler do, and must see the inputs
and DIR at the same paths (a shared file system).
"""

import argparse
import collections
import csv
import glob
import hashlib
import io
import json
import os
import pathlib
import sys
import time
import warnings

MESH_SUFFIXES = (".obj", ".off", ".ply", ".stl")
METHODS = ("g2", "g1", "biquartic", "bicubic", "idw")
FORMATS = ("msp", "mspb", "step", "iges", "obj", "ply")
# Figures of the check that the CSV summary shows, in its column order.
CSV_FIGURES = (
    "g0_max", "g1_max_rad", "g2_max_rel", "vertex_g1_max_rad", "vertex_g2_max_rel",
    "interp_pos_max", "interp_normal_max_rad", "shape_dev_max", "shape_kh_p99",
    "shape_thin_plate_energy", "shape_self_intersections", "shape_kh_p99_vs_subdivision",
    "shape_energy_vs_subdivision",
)
# What a record must share with a job for a rerun to skip it.
JOB_KEYS = ("input", "input_sha256", "method", "options", "format", "check", "samples")
# Lists of the check report (per edge, per vertex) that records leave out.
LISTS = ("edges", "vertex_list", "interior_knot_lines", "unmatched", "multiply_matched",
         "degenerate")


class BatchError(Exception):
    """A batch that cannot start: no input, an unusable folder or option."""


def expand_inputs(patterns):
    """The mesh files the patterns name, absolute, sorted, each once: a file as given, a glob
    pattern (** for any depth) by its matches, a folder by the mesh files under it."""
    found = set()
    for pattern in patterns:
        matches = glob.glob(pattern, recursive=True) if glob.has_magic(pattern) else [pattern]
        if not matches:
            raise BatchError(f"{pattern}: no file matches")
        for match in matches:
            path = pathlib.Path(match)
            if path.is_dir():
                found.update(p for p in path.rglob("*")
                             if p.is_file() and p.suffix.lower() in MESH_SUFFIXES)
            elif path.is_file():
                found.add(path)
            else:
                raise BatchError(f"{match}: no such file")
    if not found:
        raise BatchError("no mesh file (" + ", ".join(MESH_SUFFIXES) + ") among the inputs")
    return sorted(p.resolve() for p in found)


def task_names(paths):
    """One name per input for its output files: the file's stem where no other input has it,
    else its path below the inputs' common folder with separators and dots as underscores."""
    stems = collections.Counter(p.stem for p in paths)
    root = pathlib.Path(os.path.commonpath([str(p.parent) for p in paths]))
    names = [p.stem if stems[p.stem] == 1
             else str(p.relative_to(root)).replace(os.sep, "_").replace(".", "_")
             for p in paths]
    if len(set(names)) != len(names):
        raise BatchError("two inputs would write the same output name: rename one")
    return names


def sha256_of(path):
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def record_path(job):
    return pathlib.Path(job["out"]) / f"{job['name']}.record.json"


def write_atomically(path, text):
    temporary = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    temporary.write_text(text)
    os.replace(temporary, path)


def new_record(job):
    """A record of the job, with nothing done yet."""
    return {"name": job["name"], **{k: job[k] for k in JOB_KEYS}, "status": None,
            "error": None, "warnings": [], "output": None, "output_sha256": None,
            "patches": None, "figures": None, "seconds": {}}


def run_task(job):
    """One mesh: read, build, check, write. Returns its record; never raises for the mesh's
    own faults (a refusal is a record with status 'refused')."""
    import meshspline as ms

    record = new_record(job)
    out = pathlib.Path(job["out"])
    clock = time.perf_counter()

    def lap(step):
        nonlocal clock
        now = time.perf_counter()
        record["seconds"][step] = round(now - clock, 3)
        clock = now

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", ms.MeshsplineWarning)
        try:
            mesh = ms.read_mesh(job["input"])
            lap("read")
            result = ms.build(mesh, method=job["method"], threads=job["threads"],
                              **job["options"])
            lap("build")
            if job["check"]:
                report = result.check(samples=job["samples"])
                record["figures"] = {k: v for k, v in report.items() if k not in LISTS}
                lap("check")
            output = out / f"{job['name']}.{job['format']}"
            result.write(output, source=pathlib.Path(job["input"]).name)
            lap("write")
            record.update(status="built", output=output.name, output_sha256=sha256_of(output),
                          patches=len(result))
        except ms.InputError as error:
            record.update(status="refused", error=str(error))
        except OSError as error:  # the output could not be written: worth another try
            record.update(status="failed", error=described(error))
    record["warnings"] = [str(w.message) for w in caught
                          if issubclass(w.category, ms.MeshsplineWarning)]
    write_atomically(record_path(job), json.dumps(record, indent=1) + "\n")
    return record


def previous_record(job):
    """The record of an earlier run that did this job, or None."""
    try:
        record = json.loads(record_path(job).read_text())
    except (OSError, ValueError):
        return None
    same = isinstance(record, dict) and all(record.get(k) == job[k] for k in JOB_KEYS)
    if not same or record.get("status") not in ("built", "refused"):
        return None
    if record["status"] == "built":
        output = pathlib.Path(job["out"]) / record["output"]
        if not output.is_file() or sha256_of(output) != record["output_sha256"]:
            return None
    return record


def described(error):
    return f"{type(error).__name__}: {error}"


def failed_record(job, error):
    record = new_record(job)
    record.update(status="failed", error=described(error))
    return record


def summary_csv(records):
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    steps = ("read", "build", "check", "write")
    writer.writerow(["name", "input", "status", "error", "warnings", "patches", *CSV_FIGURES,
                     *(f"{s}_seconds" for s in steps)])
    for r in records:
        figures = r["figures"] or {}
        writer.writerow([r["name"], r["input"], r["status"], r["error"] or "",
                         len(r["warnings"]), "" if r["patches"] is None else r["patches"],
                         *("" if figures.get(k) is None else repr(figures[k])
                           for k in CSV_FIGURES),
                         *(r["seconds"].get(s, "") for s in steps)])
    return text.getvalue()


def parse_options(pairs):
    """KEY=VALUE pairs for meshspline.build: numbers where they parse as numbers."""
    options = {}
    for pair in pairs:
        key, separator, value = pair.partition("=")
        if not separator or not key:
            raise BatchError(f"--build-option {pair}: expected KEY=VALUE")
        if key in ("method", "threads", "mesh"):
            raise BatchError(f"--build-option {key}: set by the batch itself")
        try:
            options[key] = float(value) if any(c in value for c in ".eE") else int(value)
        except ValueError:
            options[key] = value
    return options


def run_batch(arguments, client):
    """Runs the batch on a Dask client; returns the records in name order."""
    out = pathlib.Path(arguments.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    paths = expand_inputs(arguments.inputs)
    options = parse_options(arguments.build_option)
    jobs = [{"name": name, "input": str(path), "input_sha256": sha256_of(path),
             "method": arguments.method, "options": options, "format": arguments.format,
             "check": not arguments.no_check, "samples": arguments.samples,
             "threads": arguments.threads, "out": str(out)}
            for name, path in zip(task_names(paths), paths)]
    records = {}
    to_run = []
    for job in jobs:
        record = previous_record(job)
        if record is None:
            to_run.append(job)
        else:
            records[job["name"]] = record
    print(f"batch: {len(jobs)} meshes, {len(records)} done before, {len(to_run)} to run",
          flush=True)

    from distributed import as_completed

    futures = {client.submit(run_task, job, pure=False): job for job in to_run}
    for done, future in enumerate(as_completed(futures), start=1):
        job = futures[future]
        try:
            record = future.result()
        except Exception as error:  # the task's process died or the task raised
            record = failed_record(job, error)
            write_atomically(record_path(job), json.dumps(record, indent=1) + "\n")
        records[job["name"]] = record
        detail = (f"{record['patches']} patches" if record["status"] == "built"
                  else record["error"].splitlines()[0])
        print(f"[{done}/{len(to_run)}] {job['name']}: {record['status']}: {detail}", flush=True)
    ordered = [records[job["name"]] for job in jobs]
    write_atomically(out / "summary.json", json.dumps(ordered, indent=1) + "\n")
    write_atomically(out / "summary.csv", summary_csv(ordered))
    counts = {s: sum(r["status"] == s for r in ordered) for s in ("built", "refused", "failed")}
    print(f"batch: {counts['built']} built, {counts['refused']} refused, {counts['failed']} "
          f"failed; summary in {out / 'summary.json'} and summary.csv", flush=True)
    return ordered


def argument_parser():
    parser = argparse.ArgumentParser(
        prog="python3 -m meshspline.batch",
        description="Build, check and write many meshes, each one task on a Dask cluster.")
    parser.add_argument("inputs", nargs="+",
                        help="mesh files (OBJ, OFF, PLY, STL), glob patterns (quoted; ** for any "
                             "depth) or folders (every mesh file under them)")
    parser.add_argument("--out", required=True, help="folder for the results and the summary")
    parser.add_argument("--method", default="g2", choices=METHODS,
                        help="g2 (default), g1, biquartic, bicubic or idw")
    parser.add_argument("--format", default="msp", choices=FORMATS,
                        help="output format of each result (default msp)")
    parser.add_argument("--build-option", action="append", default=[], metavar="KEY=VALUE",
                        help="a keyword of meshspline.build, e.g. normals=estimated (repeatable)")
    parser.add_argument("--samples", type=int, default=33,
                        help="checker samples per patch side (default 33)")
    parser.add_argument("--no-check", action="store_true",
                        help="write the results without measuring them")
    parser.add_argument("--threads", type=int, default=1,
                        help="threads of each task (default 1: one task per worker thread)")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="a running Dask scheduler, e.g. tcp://host:8786 (default: a "
                             "LocalCluster on this machine)")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="LocalCluster worker processes (default: the core count)")
    return parser


def main(argv=None):
    arguments = argument_parser().parse_args(argv)
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        print("meshspline.batch: error: needs Dask's distributed scheduler (Debian "
              "python3-distributed, or pip install distributed)", file=sys.stderr)
        return 2
    try:
        if arguments.scheduler:
            with Client(arguments.scheduler) as client:
                records = run_batch(arguments, client)
        else:
            with LocalCluster(n_workers=arguments.workers, threads_per_worker=1, processes=True,
                              host="127.0.0.1", dashboard_address=None) as cluster, \
                    Client(cluster) as client:
                records = run_batch(arguments, client)
    except BatchError as error:
        print(f"meshspline.batch: error: {error}", file=sys.stderr)
        return 2
    return 1 if any(r["status"] == "failed" for r in records) else 0


if __name__ == "__main__":
    # From the imported module, so that the workers find run_task by its name.
    from meshspline.batch import main as batch_main

    sys.exit(batch_main())
