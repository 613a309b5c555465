"""Tests of the Python module meshspline, run by ctest with the module's build folder on
PYTHONPATH, MESHSPLINE_TEST_DATA (tests/data) and MESHSPLINE_CLI (the command-line tool, the
C++ reference the module is compared with)."""

import json
import os
import pathlib
import re
import subprocess
import tempfile
import unittest

import numpy as np

import meshspline as ms

DATA = pathlib.Path(os.environ["MESHSPLINE_TEST_DATA"])
CLI = os.environ["MESHSPLINE_CLI"]
CUBE = DATA.parent.parent / "examples" / "cube.obj"


def franke(x, y):
    """Franke's test function F1 (Renka & Brown, ACM TOMS 792)."""
    return (0.75 * np.exp(-((9 * x - 2) ** 2 + (9 * y - 2) ** 2) / 4)
            + 0.75 * np.exp(-(9 * x + 1) ** 2 / 49 - (9 * y + 1) / 10)
            + 0.5 * np.exp(-((9 * x - 7) ** 2 + (9 * y - 3) ** 2) / 4)
            - 0.2 * np.exp(-(9 * x - 4) ** 2 - (9 * y - 7) ** 2))


def run_cli(*args):
    return subprocess.run([CLI, *map(str, args)], check=True, capture_output=True, text=True).stdout


def corner_parameters(result, patch):
    u0, u1, v0, v1 = result.domain(patch)
    return [(u0, v0), (u1, v0), (u1, v1), (u0, v1)]


class ReadmeTest(unittest.TestCase):
    def test_the_readme_python_example_runs(self):
        """The README's Python block, run as written from the repository's root (its output file
        in a scratch folder)."""
        root = pathlib.Path(__file__).resolve().parents[2]
        text = (root / "README.md").read_text()
        block = re.search(r"From Python.*?```python\n(.*?)```", text, re.S).group(1)
        with tempfile.TemporaryDirectory() as scratch:
            code = block.replace('"cube.step"', repr(str(pathlib.Path(scratch) / "cube.step")))
            cwd = os.getcwd()
            try:
                os.chdir(root)
                namespace = {}
                exec(compile(code, "README.md", "exec"), namespace)
            finally:
                os.chdir(cwd)
            self.assertTrue((pathlib.Path(scratch) / "cube.step").exists())
        self.assertEqual(namespace["grid"]["P"].shape, (6, 16, 16, 3))
        self.assertEqual(namespace["grad"].shape, (50, 2))


class MeshTest(unittest.TestCase):
    def test_read_mesh_gives_arrays(self):
        mesh = ms.read_mesh(CUBE)
        self.assertEqual(mesh.positions.shape, (8, 3))
        self.assertFalse(mesh.positions.flags.writeable)
        self.assertEqual(len(mesh.faces), 6)
        self.assertEqual(mesh.faces[0], [3, 2, 1, 0])  # "f 4//4 3//3 2//2 1//1"
        # the file's normals are the unit vectors from the centre to the corners
        np.testing.assert_allclose(
            mesh.normals, mesh.positions / np.linalg.norm(mesh.positions, axis=1)[:, None],
            rtol=0, atol=1e-15)

    def test_mesh_from_arrays(self):
        cube = ms.read_mesh(CUBE)
        mesh = ms.Mesh(np.array(cube.positions), cube.faces)
        np.testing.assert_array_equal(mesh.positions, cube.positions)
        self.assertIsNone(mesh.normals)
        with_normals = ms.Mesh(cube.positions, cube.faces, cube.normals)
        np.testing.assert_array_equal(with_normals.normals, cube.normals)

    def test_bad_mesh_arrays_are_input_errors(self):
        self.assertTrue(issubclass(ms.InputError, ValueError))
        self.assertEqual(ms.InputError.__module__, "meshspline")
        cube = ms.read_mesh(CUBE)
        with self.assertRaisesRegex(ms.InputError, r"^face 1 uses vertex 8 but there are 8"):
            ms.Mesh(cube.positions, [[0, 1, 2], [0, 1, 8]])
        with self.assertRaisesRegex(ValueError, r"^face 0 has 2 corners"):
            ms.Mesh(cube.positions, [[0, 1]])
        with self.assertRaisesRegex(ValueError, r"^positions must be an array of shape \(n, 3\)"):
            ms.Mesh(np.zeros((4, 2)), [[0, 1, 2]])
        bad = np.array(cube.positions)
        bad[5, 1] = np.nan
        with self.assertRaisesRegex(ValueError, r"^positions row 5 is not finite"):
            ms.Mesh(bad, cube.faces)
        with self.assertRaisesRegex(ValueError, r"^normals has 3 rows for 8 vertices"):
            ms.Mesh(cube.positions, cube.faces, np.ones((3, 3)))
        with self.assertRaisesRegex(ms.InputError, r"garbage\.obj:1: binary data"):
            ms.read_mesh(DATA / "bad" / "garbage.obj")


class CoonsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.mesh = ms.read_mesh(CUBE)
        cls.result = ms.build(cls.mesh, method="g2")

    def test_g2_on_the_cube(self):
        r = self.result
        self.assertEqual((r.method, r.patch_count), ("g2", 6))
        self.assertEqual(r.build_figures["quads"], 6)
        figures = r.check()
        self.assertEqual(figures["patches"], 6)
        self.assertEqual(figures["shared_edges"], 12)
        self.assertEqual(figures["unmatched_boundaries"], 0)
        self.assertEqual(figures["interp_vertices"], 8)
        self.assertLessEqual(figures["interp_pos_max"], 1e-12)
        self.assertLessEqual(figures["interp_normal_max_rad"], 1e-8)
        self.assertLessEqual(figures["g0_max"], 1e-10)
        self.assertLessEqual(figures["g1_max_rad"], 1e-8)
        self.assertLessEqual(figures["vertex_g1_max_rad"], 1e-8)
        self.assertLessEqual(figures["g2_max_rel"], 1e-6)
        self.assertLessEqual(figures["vertex_g2_max_rel"], 1e-6)

    def test_evaluate_matches_the_mesh_and_finite_differences(self):
        r = self.result
        positions, normals = self.mesh.positions, self.mesh.normals
        for patch in range(r.patch_count):
            for u, v in corner_parameters(r, patch):
                d = r.evaluate(patch, u, v)
                vertex = np.argmin(np.linalg.norm(positions - d[0, 0], axis=1))
                self.assertLessEqual(np.linalg.norm(positions[vertex] - d[0, 0]), 1e-13)
                n = np.cross(d[1, 0], d[0, 1])
                self.assertGreater(np.dot(n / np.linalg.norm(n), normals[vertex]), 1 - 1e-12)
        # d[k, l] = d^(k+l) S / du^k dv^l against central differences of the point and of d[1, 0]
        u, v, h = 0.37, 0.61, 1e-5
        d = r.evaluate(2, u, v, order=2)
        self.assertEqual(d.shape, (3, 3, 3))
        point = lambda u, v: r.evaluate(2, u, v, order=0)[0, 0]
        su = lambda u, v: r.evaluate(2, u, v)[1, 0]
        scale = np.linalg.norm(d[1, 0])
        np.testing.assert_allclose(d[1, 0], (point(u + h, v) - point(u - h, v)) / (2 * h),
                                   atol=1e-8 * scale)
        np.testing.assert_allclose(d[0, 1], (point(u, v + h) - point(u, v - h)) / (2 * h),
                                   atol=1e-8 * scale)
        np.testing.assert_allclose(d[1, 1], (su(u, v + h) - su(u, v - h)) / (2 * h),
                                   atol=1e-7 * scale)
        np.testing.assert_allclose(d[2, 0], (su(u + h, v) - su(u - h, v)) / (2 * h),
                                   atol=1e-7 * scale)
        with self.assertRaisesRegex(ValueError, r"outside patch 2's domain"):
            r.evaluate(2, 1.5, 0.5)
        # A parameter just outside is named to its last digit, not rounded back inside.
        domain = r.domain(2)
        outside = float(np.nextafter(domain[1], np.inf))
        with self.assertRaises(ValueError) as caught:
            r.evaluate(2, outside, domain[2])
        named = re.fullmatch(r"\(u, v\) = \((\S+), (\S+)\) is outside patch 2's domain "
                             r"\[(\S+), (\S+)\] x \[(\S+), (\S+)\]", str(caught.exception))
        self.assertIsNotNone(named, str(caught.exception))
        self.assertEqual([float(x) for x in named.groups()], [outside, domain[2], *domain])
        with self.assertRaisesRegex(ValueError, r"^patch 6 does not exist \(6 patches\)"):
            r.evaluate(6, 0.5, 0.5)

    def test_check_is_the_json_of_the_cli(self):
        with tempfile.TemporaryDirectory() as folder:
            msp = pathlib.Path(folder) / "cube.msp"
            self.result.write(msp, source="cube.obj")
            run_cli("check", msp, "--mesh", CUBE, "--json", pathlib.Path(folder) / "check.json")
            cli = json.loads((pathlib.Path(folder) / "check.json").read_text())
        self.assertEqual(self.result.check(), cli)
        self.assertNotEqual(self.result.check(samples=65)["samples_per_edge"], cli["samples_per_edge"])
        with self.assertRaisesRegex(ValueError, r"samples must be at least 33"):
            self.result.check(samples=10)

    def test_write_and_read_back(self):
        r = self.result
        with tempfile.TemporaryDirectory() as folder:
            folder = pathlib.Path(folder)
            for name in ["cube.msp", "cube.mspb", "cube.step", "cube.iges"]:
                r.write(folder / name)
                back = ms.read_result(folder / name)
                self.assertEqual(back.patch_count, r.patch_count, name)
                self.assertEqual(back.build_figures, {})
                for patch in range(r.patch_count):
                    for u, v in [(0.2, 0.3), (0.9, 0.55)]:
                        np.testing.assert_allclose(back.evaluate(patch, u, v, order=0),
                                                   r.evaluate(patch, u, v, order=0),
                                                   rtol=0, atol=1e-12, err_msg=name)
            self.assertEqual(ms.read_result(folder / "cube.msp").method, "g2")
            self.assertEqual(ms.read_result(folder / "cube.mspb").method, "g2")
            # welded 5 x 5 grids on the six patches: 6 * 9 + 12 * 3 + 8 vertices
            r.write(folder / "cube.obj", samples=5)
            lines = (folder / "cube.obj").read_text().splitlines()
            self.assertEqual(sum(line.startswith("v ") for line in lines), 98)
            r.write(folder / "cube.ply", samples=5, ascii=True)
            self.assertIn("element vertex 98", (folder / "cube.ply").read_text())
            with self.assertRaisesRegex(ValueError, r"unknown extension '\.stl'"):
                r.write(folder / "cube.stl")
            self.assertFalse((folder / "cube.stl").exists())
            with self.assertRaisesRegex(FileNotFoundError, r"missing\.msp: no such file"):
                ms.read_result(folder / "missing.msp")

    def test_g1_and_biquartic(self):
        for method in ["g1", "biquartic"]:
            r = ms.build(self.mesh, method=method, tangents="classic")
            self.assertEqual(r.method, method)
            figures = r.check()
            self.assertLessEqual(figures["interp_pos_max"], 1e-12, method)
            self.assertLessEqual(figures["g1_max_rad"], 1e-8, method)
        self.assertLessEqual(ms.build(self.mesh, method="biquartic").build_figures["max_g1_residual"],
                             1e-10)

    def test_triangles_paired_or_split(self):
        """The cube with each face split along a diagonal: paired, its six quads come back."""
        faces = np.asarray(self.mesh.faces)
        triangles = np.vstack([faces[:, [0, 1, 2]], faces[:, [0, 2, 3]]])
        cube = ms.Mesh(self.mesh.positions, triangles)
        self.assertEqual(ms.build(cube, method="g2").patch_count, 6)
        self.assertEqual(ms.build(cube, method="g1", triangles="split").patch_count, 36)
        with self.assertRaisesRegex(ValueError, r"^triangles must be paired or split, not 'fan'"):
            ms.build(cube, triangles="fan")

    def test_interior_fair_or_coons(self):
        """catmark_lefthanded: its thin bevel quads pinch with the Coons Boolean sum's interiors
        ('coons'); faired, they bend far less (thin-plate energy 9.5e4 -> 3e3 on g2), with the
        continuity kept."""
        mesh = ms.read_mesh(DATA / "corpus" / "real" / "catmark_lefthanded.obj")
        for method in ["g2", "g1"]:
            fair = ms.build(mesh, method=method).check()
            coons = ms.build(mesh, method=method, interior="coons").check()
            self.assertLess(fair["shape_thin_plate_energy"], 0.7 * coons["shape_thin_plate_energy"])
            self.assertLessEqual(fair["g1_max_rad"], 1e-8, method)
        with self.assertRaisesRegex(ValueError, r"^interior must be 'fair' or 'coons', not 'x'"):
            ms.build(self.mesh, interior="x")

    def test_sample_grid_and_evaluate_many(self):
        """Whole grids and point lists in one call each: the values of evaluate at the same
        parameters, the normals unit, the same bits on one thread and on all."""
        r = self.result
        grid = r.sample_grid(5, derivatives=2)
        self.assertEqual(sorted(grid), ["N", "P", "Pu", "Puu", "Puv", "Pv", "Pvv"])
        for name in grid:
            self.assertEqual(grid[name].shape, (6, 5, 5, 3), name)
        u0, u1, v0, v1 = r.domain(4)
        u, v = u0 + 0.75 * (u1 - u0), v0 + 0.25 * (v1 - v0)
        d = r.evaluate(4, u, v, order=2)
        for name, (k, l) in {"P": (0, 0), "Pu": (1, 0), "Pv": (0, 1), "Puu": (2, 0),
                             "Puv": (1, 1), "Pvv": (0, 2)}.items():
            np.testing.assert_allclose(grid[name][4, 3, 1], d[k, l], rtol=1e-12, atol=1e-12,
                                       err_msg=name)
        np.testing.assert_allclose(np.linalg.norm(grid["N"], axis=-1), 1.0, rtol=1e-14)
        self.assertEqual(sorted(r.sample_grid(3)), ["P"])
        listed = r.evaluate_many(np.array([4, 0, 4]), [u, u0, u], [v, v0, v], derivatives=1)
        self.assertEqual(listed["P"].shape, (3, 3))
        np.testing.assert_array_equal(listed["P"][0], listed["P"][2])
        np.testing.assert_allclose(listed["Pu"][0], d[1, 0], rtol=1e-13, atol=1e-13)
        one = ms.build(self.mesh, method="g2", threads=1).sample_grid(9, derivatives=1)
        every = r.sample_grid(9, derivatives=1)
        for name in one:
            np.testing.assert_array_equal(one[name], every[name], err_msg=name)
        with self.assertRaisesRegex(ValueError, r"^sample 1: patch 6 does not exist \(6 patches\)"):
            r.evaluate_many([0, 6], [0.5, 0.5], [0.5, 0.5])
        with self.assertRaisesRegex(ValueError, r"^derivatives must be 0, 1 or 2, not 3"):
            r.sample_grid(4, derivatives=3)
        with self.assertRaisesRegex(ValueError, r"^threads must be 0 \(all cores\) or more"):
            ms.build(self.mesh, threads=-1)

    def test_evaluate_takes_arrays(self):
        r = self.result
        u = np.array([[0.5, 0.1], [0.2, 0.9]])
        v = np.array([[0.25, 0.3], [0.4, 0.5]])
        d = r.evaluate(3, u, v, order=2)
        self.assertEqual(d.shape, (2, 2, 3, 3, 3))
        for i in range(2):
            for j in range(2):
                np.testing.assert_array_equal(d[i, j], r.evaluate(3, u[i, j], v[i, j], order=2))
        self.assertEqual(r.evaluate(3, np.float64(0.5), np.float32(0.25)).shape, (2, 2, 3))
        with self.assertRaisesRegex(ValueError, r"^u and v must have the same shape"):
            r.evaluate(3, [0.1, 0.2], [0.3])

    def test_result_is_a_sequence_of_patches(self):
        r = self.result
        self.assertEqual(len(r), 6)
        patches = list(r)
        self.assertEqual(len(patches), 6)
        self.assertEqual(patches[0]["degree"], (11, 11))
        self.assertEqual(patches[0]["control_points"].shape, (30, 30, 3))
        np.testing.assert_array_equal(r[-1]["control_points"], patches[5]["control_points"])
        # The cube's patches stand on its faces; their corners are its vertices.
        self.assertEqual(sorted(p["face"] for p in patches), list(range(6)))
        self.assertTrue(all(0 <= c < 8 for p in patches for c in p["corners"]))
        corner = r.evaluate(0, *r.domain(0)[::2], order=0)[0, 0]
        np.testing.assert_allclose(corner, patches[0]["control_points"][0, 0], atol=1e-15)
        with self.assertRaises(IndexError):
            r[6]

    def test_version_missing_files_and_warning_category(self):
        self.assertRegex(ms.__version__, r"^\d+\.\d+\.\d+$")
        self.assertTrue(issubclass(ms.MeshsplineWarning, UserWarning))
        with self.assertRaisesRegex(FileNotFoundError, r"none\.obj: no such file"):
            ms.read_mesh(DATA / "none.obj")
        with self.assertRaisesRegex(FileNotFoundError, r"none\.msp: no such file"):
            ms.read_result(DATA / "none.msp")
        # catmark_lefthanded's biquartic patches fold (docs/biquartic.md): the build says so.
        mesh = ms.read_mesh(DATA / "corpus" / "real" / "catmark_lefthanded.obj")
        with self.assertWarnsRegex(ms.MeshsplineWarning, r"patches fold"):
            result = ms.build(mesh, method="biquartic")
        self.assertGreater(result.build_figures["folded_patches"], 0)

    def test_repair_merges_a_duplicated_vertex(self):
        """One face of the cube uses a copy of vertex 0: g2 refuses the open mesh, repair merges."""
        positions = np.vstack([self.mesh.positions, self.mesh.positions[:1]])
        faces = [list(f) for f in self.mesh.faces]
        k = next(i for i, f in enumerate(faces) if 0 in f)
        faces[k] = [8 if v == 0 else v for v in faces[k]]
        broken = ms.Mesh(positions, faces)
        with self.assertRaisesRegex(ValueError, r"^mesh: open: 4 boundary edges in 1 loops"):
            ms.build(broken, method="g2")
        repaired, counts = ms.repair(broken)
        self.assertEqual(counts["merged_vertices"], 1)
        self.assertEqual(counts["removed_vertices"], 1)
        self.assertEqual(len(counts["actions"]), 2)
        self.assertEqual(len(repaired.positions), 8)
        self.assertEqual(ms.build(repaired, method="g2").patch_count, 6)
        with self.assertRaisesRegex(ValueError, r"merge-tolerance must be a number from 0 to below 1"):
            ms.repair(broken, merge_tolerance=2.0)

    def test_open_mesh_is_refused_with_the_reason(self):
        open_cube = ms.Mesh(self.mesh.positions, self.mesh.faces[:-1])
        with self.assertRaisesRegex(ValueError, r"^mesh: open: 4 boundary edges in 1 loops; the "
                                                r"Coons methods \(g2, g1\) need a closed mesh"):
            ms.build(open_cube, method="g2")
        with self.assertRaisesRegex(ValueError, r"^method 'g3' is not known"):
            ms.build(self.mesh, method="g3")
        with self.assertRaisesRegex(ValueError, r"^tangents must be"):
            ms.build(self.mesh, tangents="spiral")
        with self.assertRaisesRegex(ValueError, r"needs a Clough-Tocher height field"):
            self.result.value_and_gradient(np.zeros((1, 2)))


class NormalsTest(unittest.TestCase):
    """build(normals=...): auto replaces a flipped file normal with a warning, file refuses it
    (biquartic), estimated equals the build without the file's normals."""

    @classmethod
    def setUpClass(cls):
        cube = ms.read_mesh(CUBE)
        normals = np.array(cube.normals)
        normals[6] = -normals[6]
        cls.flipped = ms.Mesh(cube.positions, cube.faces, normals)
        cls.bare = ms.Mesh(cube.positions, cube.faces)

    def test_auto_replaces_and_warns(self):
        with self.assertWarnsRegex(UserWarning, r"^the file's normal is not used at 1 of 8 "
                                                r"vertices, estimated there instead: vertex 6 is "
                                                r"125\.26"):
            r = ms.build(self.flipped, method="biquartic")
        self.assertEqual(r.build_figures["replaced_normals"], 1)

    def test_file_refuses(self):
        with self.assertRaisesRegex(ValueError, r"^the normal at vertex 6 \(counted from 0\) is 125\.26"):
            ms.build(self.flipped, method="biquartic", normals="file")
        with self.assertRaisesRegex(ValueError, r"^normals must be auto, file or estimated"):
            ms.build(self.flipped, normals="given")

    def test_estimated_ignores_the_file(self):
        for method in ["g2", "bicubic"]:
            a = ms.build(self.flipped, method=method, normals="estimated")
            b = ms.build(self.bare, method=method)
            self.assertEqual(a.build_figures["replaced_normals"], 0)
            for p in range(a.patch_count):
                for uv in corner_parameters(a, p):
                    np.testing.assert_array_equal(a.evaluate(p, *uv), b.evaluate(p, *uv))


class IdwTest(unittest.TestCase):
    """build(method='idw'): seed 001 Sec. 4.1's exact IDW patches, as cubic B-spline fits."""

    SPHERE = DATA / "corpus" / "generated" / "cubesphere_2.obj"

    @classmethod
    def setUpClass(cls):
        cls.mesh = ms.read_mesh(cls.SPHERE)
        cls.result = ms.build(cls.mesh, method="idw", fit_tol=1e-3)

    def test_fits_interpolate_the_mesh_and_meet_with_g1_to_the_fit_accuracy(self):
        r = self.result
        self.assertEqual((r.method, r.patch_count), ("idw", 24))
        self.assertLessEqual(r.build_figures["max_fit_error"], 1e-3)
        self.assertGreater(r.build_figures["max_fit_error"], 0)  # IDW patches are not polynomial
        figures = r.check()
        self.assertEqual(figures["unmatched_boundaries"], 0)
        self.assertEqual(figures["interp_vertices"], 26)
        self.assertLessEqual(figures["interp_pos_max"], 1e-12)
        self.assertLessEqual(figures["interp_normal_max_rad"], 1e-10)
        self.assertLessEqual(figures["g0_max"], 1e-10)
        self.assertLessEqual(figures["vertex_g1_max_rad"], 1e-8)
        # G1 across the edges only to the fit's accuracy: 3.7e-3 rad at fit_tol 1e-3 (the CLI
        # test's figure), and a tighter fit meets closer.
        print(f"idw cubesphere_2 edges G1: {figures['g1_max_rad']:.3g} rad at fit_tol 1e-3")
        self.assertLessEqual(figures["g1_max_rad"], 4.5e-3)
        tight = ms.build(self.mesh, method="idw", fit_tol=1e-5)
        self.assertLessEqual(tight.build_figures["max_fit_error"], 1e-5)
        self.assertGreater(tight.build_figures["max_spans"], r.build_figures["max_spans"])
        self.assertLess(tight.check()["g1_max_rad"], 0.2 * figures["g1_max_rad"])

    def test_corners_are_the_mesh_vertices(self):
        r = self.result
        positions = self.mesh.positions
        for patch in range(r.patch_count):
            for u, v in corner_parameters(r, patch):
                d = r.evaluate(patch, u, v)
                vertex = np.argmin(np.linalg.norm(positions - d[0, 0], axis=1))
                self.assertLessEqual(np.linalg.norm(positions[vertex] - d[0, 0]), 1e-13)

    def test_same_result_as_the_cli(self):
        with tempfile.TemporaryDirectory() as folder:
            folder = pathlib.Path(folder)
            run_cli("build", self.SPHERE, "--method", "idw", "--fit-tol", "1e-3", "-o",
                    folder / "cli.msp")
            self.result.write(folder / "python.msp", source=str(self.SPHERE))
            self.assertEqual((folder / "python.msp").read_bytes(), (folder / "cli.msp").read_bytes())

    def test_bad_tolerance_and_triangles_are_value_errors(self):
        for tol in [0, -1, float("nan")]:
            with self.assertRaisesRegex(ValueError, r"^fit_tol must be a number > 0"):
                ms.build(self.mesh, method="idw", fit_tol=tol)
        with self.assertRaisesRegex(ValueError, r"^fit_tol must be a number > 0, not -1e-09$"):
            ms.build(self.mesh, method="idw", fit_tol=-1e-9)
        with self.assertRaisesRegex(ValueError, r"--method idw needs a quad mesh"):
            ms.build(ms.read_mesh(DATA / "corpus" / "real" / "tet.obj"), method="idw")


class TangentLengthTest(unittest.TestCase):
    def test_chord_lengths_follow_the_torus_closer(self):
        """torus_6x4 (R = 2, r = 1): max distance to the torus over a 9 x 9 grid per patch."""
        mesh = ms.read_mesh(DATA.parent.parent / "examples" / "torus_6x4.obj")

        def worst(result):
            d = 0.0
            for patch in range(result.patch_count):
                u0, u1, v0, v1 = result.domain(patch)
                for u in np.linspace(u0, u1, 9):
                    for v in np.linspace(v0, v1, 9):
                        x, y, z = result.evaluate(patch, u, v, order=0)[0, 0]
                        d = max(d, abs(np.hypot(np.hypot(x, y) - 2.0, z) - 1.0))
            return d

        # The revolution tangents (Sec. 4), exact in direction on a torus; docs/coons.md.
        projection = worst(ms.build(mesh, method="g2", tangents="revolution",
                                    tangent_length="projection"))
        chord = worst(ms.build(mesh, method="g2", tangents="revolution", tangent_length="chord"))
        print(f"torus_6x4 max distance / r: projection {projection:.4g}, chord {chord:.4g}")
        self.assertLess(chord, 0.5 * projection)
        with self.assertRaisesRegex(ValueError, r"^tangent_length must be"):
            ms.build(mesh, tangent_length="arc")


class CloughTocherTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        xy = np.loadtxt(DATA / "corpus" / "scattered" / "franke100.xy")
        cls.points = np.column_stack([xy, franke(xy[:, 0], xy[:, 1])])
        cls.result = ms.build_points(cls.points)

    def test_interpolates_the_data(self):
        r = self.result
        self.assertTrue(r.method.startswith("ct-height"), r.method)
        self.assertEqual(r.patch_count, 3 * r.build_figures["triangles"])
        values, gradients = r.value_and_gradient(self.points[:, :2])
        self.assertEqual(gradients.shape, (100, 2))
        np.testing.assert_allclose(values, self.points[:, 2], rtol=0, atol=1e-14)
        figures = r.check()
        # C1: the normals agree up to rounding (measured 1.8e-11 rad); 1e-8 rad is the G1 limit
        # the Coons acceptance figures use
        self.assertLessEqual(figures["g1_max_rad"], 1e-8)

    def test_gradient_is_the_derivative_of_the_value(self):
        rng = np.random.default_rng(7)
        xy = rng.uniform(0.2, 0.8, size=(50, 2))
        h = 1e-6
        values, gradients = self.result.value_and_gradient(xy)
        self.assertFalse(np.isnan(values).any())
        for axis in range(2):
            step = np.zeros(2)
            step[axis] = h
            difference = (self.result.value_and_gradient(xy + step)[0]
                          - self.result.value_and_gradient(xy - step)[0]) / (2 * h)
            np.testing.assert_allclose(gradients[:, axis], difference, rtol=0, atol=1e-6)

    def test_same_figures_as_the_cli_eval(self):
        rng = np.random.default_rng(11)
        xy = np.vstack([rng.uniform(0, 1, size=(200, 2)), [[5.0, 5.0]]])
        values, gradients = self.result.value_and_gradient(xy)
        with tempfile.TemporaryDirectory() as folder:
            msp = pathlib.Path(folder) / "franke.msp"
            at = pathlib.Path(folder) / "at.xy"
            self.result.write(msp)
            np.savetxt(at, xy, fmt="%.17g")
            cli = np.loadtxt(run_cli("eval", msp, "--at", at).splitlines())
        self.assertEqual(cli.shape, (201, 5))
        np.testing.assert_array_equal(cli[:, 0:2], xy)
        np.testing.assert_array_equal(cli[:, 2], values)  # NaN outside, in both
        np.testing.assert_array_equal(cli[:, 3:5], gradients)
        self.assertTrue(np.isnan(values[-1]))
        self.assertGreater(np.count_nonzero(~np.isnan(values)), 150)

    def test_read_back_result_evaluates_the_same(self):
        xy = np.array([[0.5, 0.5], [0.25, 0.7]])
        with tempfile.TemporaryDirectory() as folder:
            msp = pathlib.Path(folder) / "franke.msp"
            self.result.write(msp)
            back = ms.read_result(msp)
        for a, b in zip(back.value_and_gradient(xy), self.result.value_and_gradient(xy)):
            np.testing.assert_array_equal(a, b)

    def test_ddt_and_surface_modes(self):
        ddt = ms.build_points(self.points, triangulation="ddt")
        self.assertLessEqual(ddt.build_figures["final_energy"], ddt.build_figures["initial_energy"])
        values, _ = ddt.value_and_gradient(self.points[:, :2])
        np.testing.assert_allclose(values, self.points[:, 2], rtol=0, atol=1e-14)
        surface = ms.build_points(self.points, mode="surface")
        self.assertTrue(surface.method.startswith("ct-surface"), surface.method)
        with self.assertRaisesRegex(ValueError, r"needs a Clough-Tocher height field"):
            surface.value_and_gradient(self.points[:, :2])
        with self.assertRaisesRegex(ValueError, r"^mode must be 'height' or 'surface'"):
            ms.build_points(self.points, mode="volume")
        with self.assertRaisesRegex(ValueError, r"^points must be an array of shape \(n, 3\)"):
            ms.build_points(self.points[:, :2])

    def test_fewer_than_three_points_are_refused(self):  # crashed before scripts/fuzz found it
        for mode in ("height", "surface"):
            for n in range(3):
                with self.assertRaisesRegex(ms.InputError, rf"^{n} points: a triangulation needs 3"):
                    ms.build_points(self.points[:n], mode=mode)


if __name__ == "__main__":
    unittest.main()
