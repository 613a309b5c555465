"""`python3 -m meshspline.batch` on a LocalCluster of 2 workers and on a scheduler with 2 workers
of its own (loopback): one row per mesh,
refusals beside built results, the same records and bytes run to run, reruns that skip what is
done, failures recorded and tried again. Run by ctest with the package's build folder on
PYTHONPATH and MESHSPLINE_TEST_DATA (tests/data)."""

import csv
import hashlib
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

import meshspline as ms

DATA = pathlib.Path(os.environ["MESHSPLINE_TEST_DATA"])
MESHES = [DATA / "corpus" / "real" / f"{name}.obj"
          for name in ("tet", "catmark_cube", "catmark_torus", "catmark_fvar_bound0")]
GARBAGE = DATA / "bad" / "garbage.obj"


def batch(*arguments):
    return subprocess.run([sys.executable, "-m", "meshspline.batch", "--workers", "2",
                           *map(str, arguments)], capture_output=True, text=True)


def without_seconds(records):
    return [{k: v for k, v in r.items() if k != "seconds"} for r in records]


class BatchTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.scratch = tempfile.TemporaryDirectory()
        root = pathlib.Path(cls.scratch.name)
        cls.inputs = root / "inputs"
        cls.inputs.mkdir()
        for mesh in MESHES + [GARBAGE]:
            shutil.copy(mesh, cls.inputs)
        cls.out = root / "first"
        cls.first = batch(cls.inputs / "*.obj", "--out", cls.out)
        cls.records = json.loads((cls.out / "summary.json").read_text())

    @classmethod
    def tearDownClass(cls):
        cls.scratch.cleanup()

    def test_every_mesh_has_a_row_built_or_refused(self):
        self.assertEqual(self.first.returncode, 0, self.first.stderr)
        self.assertEqual([r["name"] for r in self.records],
                         ["catmark_cube", "catmark_fvar_bound0", "catmark_torus", "garbage", "tet"])
        status = {r["name"]: r["status"] for r in self.records}
        self.assertEqual(status, {"catmark_cube": "built", "catmark_fvar_bound0": "refused",
                                  "catmark_torus": "built", "garbage": "refused", "tet": "built"})
        errors = {r["name"]: r["error"] for r in self.records}
        self.assertRegex(errors["catmark_fvar_bound0"], r"catmark_fvar_bound0\.obj: open: 16 "
                                                        r"boundary edges in 1 loops")
        self.assertRegex(errors["garbage"], r"garbage\.obj:1: binary data in a text file")
        self.assertIn("batch: 3 built, 2 refused, 0 failed", self.first.stdout)

    def test_records_hold_the_figures_and_output_of_a_build_in_this_process(self):
        torus = next(r for r in self.records if r["name"] == "catmark_torus")
        result = ms.build(ms.read_mesh(self.inputs / "catmark_torus.obj"), method="g2",
                          threads=1)
        report = result.check(samples=33)
        for key in ("g1_max_rad", "g2_max_rel", "shape_dev_max", "shape_kh_p99",
                    "shape_energy_vs_subdivision", "shape_self_intersections"):
            self.assertEqual(torus["figures"][key], report[key], key)
        self.assertNotIn("edges", torus["figures"])
        self.assertEqual(torus["patches"], len(result))
        output = self.out / "catmark_torus.msp"
        self.assertEqual(torus["output_sha256"], hashlib.sha256(output.read_bytes()).hexdigest())
        self.assertEqual(len(ms.read_result(output)), 32)
        self.assertEqual(json.loads((self.out / "catmark_torus.record.json").read_text()), torus)

    def test_csv_summary_has_the_same_rows(self):
        with open(self.out / "summary.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([(row["name"], row["status"]) for row in rows],
                         [(r["name"], r["status"]) for r in self.records])
        torus = next(row for row in rows if row["name"] == "catmark_torus")
        self.assertEqual(float(torus["shape_kh_p99"]),
                         next(r for r in self.records
                              if r["name"] == "catmark_torus")["figures"]["shape_kh_p99"])

    def test_a_second_run_gives_the_same_records_and_bytes(self):
        with tempfile.TemporaryDirectory() as second:
            again = batch(self.inputs / "*.obj", "--out", second)
            self.assertEqual(again.returncode, 0, again.stderr)
            records = json.loads((pathlib.Path(second) / "summary.json").read_text())
            self.assertEqual(without_seconds(records), without_seconds(self.records))
            for r in records:
                if r["output"]:
                    self.assertEqual((pathlib.Path(second) / r["output"]).read_bytes(),
                                     (self.out / r["output"]).read_bytes())

    def test_a_rerun_skips_what_is_done_and_redoes_a_changed_input(self):
        with tempfile.TemporaryDirectory() as root:
            inputs = pathlib.Path(root) / "inputs"
            shutil.copytree(self.inputs, inputs)
            out = pathlib.Path(root) / "out"
            shutil.copytree(self.out, out)
            rerun = batch(inputs / "*.obj", "--out", out)
            self.assertIn("batch: 5 meshes, 0 done before, 5 to run", rerun.stdout)  # new paths
            summary = (out / "summary.json").read_bytes()
            rerun = batch(inputs / "*.obj", "--out", out)
            self.assertIn("batch: 5 meshes, 5 done before, 0 to run", rerun.stdout)
            self.assertEqual((out / "summary.json").read_bytes(), summary)
            other_samples = batch(inputs / "*.obj", "--out", out, "--samples", "9")
            self.assertIn("batch: 5 meshes, 0 done before, 5 to run", other_samples.stdout)
            batch(inputs / "*.obj", "--out", out)
            with open(inputs / "tet.obj", "a") as f:
                f.write("# changed\n")
            rerun = batch(inputs / "*.obj", "--out", out)
            self.assertIn("batch: 5 meshes, 4 done before, 1 to run", rerun.stdout)
            self.assertIn("[1/1] tet: built: 12 patches", rerun.stdout)

    def test_failed_tasks_are_recorded_and_tried_again(self):
        with tempfile.TemporaryDirectory() as out:
            failed = batch(MESHES[0], MESHES[1], "--out", out, "--build-option", "fit_tol=abc")
            self.assertEqual(failed.returncode, 1)
            records = json.loads((pathlib.Path(out) / "summary.json").read_text())
            self.assertEqual([r["status"] for r in records], ["failed", "failed"])
            self.assertRegex(records[0]["error"], r"^TypeError: build\(\): incompatible")
            again = batch(MESHES[0], MESHES[1], "--out", out, "--build-option", "fit_tol=abc")
            self.assertIn("batch: 2 meshes, 0 done before, 2 to run", again.stdout)

    def test_a_running_scheduler_and_its_workers_run_the_tasks(self):
        with tempfile.TemporaryDirectory() as root:
            address_file = pathlib.Path(root) / "scheduler.json"
            common = ["--scheduler-file", str(address_file), "--no-dashboard"]
            scheduler = subprocess.Popen(["dask", "scheduler", "--host", "127.0.0.1", "--port",
                                          "0", *common], stderr=subprocess.DEVNULL)
            workers = None
            try:
                for _ in range(300):
                    if address_file.is_file() and address_file.stat().st_size:
                        break
                    time.sleep(0.1)
                self.assertTrue(address_file.is_file(), "the scheduler wrote no address")
                workers = subprocess.Popen(["dask", "worker", "--nworkers", "2", "--nthreads",
                                            "1", *common], stderr=subprocess.DEVNULL)
                address = json.loads(address_file.read_text())["address"]
                out = pathlib.Path(root) / "out"
                run = batch(self.inputs / "*.obj", "--out", out, "--scheduler", address)
                self.assertEqual(run.returncode, 0, run.stderr)
                records = json.loads((out / "summary.json").read_text())
                self.assertEqual(without_seconds(records), without_seconds(self.records))
            finally:
                started = [p for p in (workers, scheduler) if p]
                for process in started:
                    process.terminate()
                for process in started:
                    process.wait(timeout=60)

    def test_inputs_that_name_nothing_are_an_error(self):
        with tempfile.TemporaryDirectory() as out:
            missing = batch(self.inputs / "*.stl", "--out", out)
            self.assertEqual(missing.returncode, 2)
            self.assertRegex(missing.stderr, r"meshspline\.batch: error: .*\*\.stl: no file matches")
            empty = batch(out, "--out", out)
            self.assertEqual(empty.returncode, 2)
            self.assertRegex(empty.stderr, r"meshspline\.batch: error: no mesh file \(\.obj")


if __name__ == "__main__":
    unittest.main()
