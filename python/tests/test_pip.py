"""`pip install .` into a fresh venv made with --system-site-packages (numpy from Debian), with no
index and no build isolation (nothing downloaded): the build backend (setup.py) drives CMake in
the configured build folder MESHSPLINE_CMAKE_BUILD_DIR, and the venv's interpreter imports the
installed package, not the build's, and builds with it. Run by ctest with MESHSPLINE_SOURCE_DIR,
MESHSPLINE_CMAKE_BUILD_DIR, MESHSPLINE_CLI and MESHSPLINE_TEST_DATA."""

import os
import pathlib
import subprocess
import sys
import tempfile
import unittest

SOURCE = pathlib.Path(os.environ["MESHSPLINE_SOURCE_DIR"])
CUBE = pathlib.Path(os.environ["MESHSPLINE_TEST_DATA"]) / "corpus" / "generated" / "cube.obj"


class PipInstallTest(unittest.TestCase):
    def test_pip_install_into_a_venv(self):
        with tempfile.TemporaryDirectory() as root:
            venv = pathlib.Path(root) / "venv"
            subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)],
                           check=True)
            python = str(venv / "bin" / "python")
            environment = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
            pip = subprocess.run([python, "-m", "pip", "install", "--no-build-isolation",
                                  "--no-index", str(SOURCE)], env=environment,
                                 capture_output=True, text=True)
            self.assertEqual(pip.returncode, 0, pip.stdout + pip.stderr)
            self.assertIn("Successfully installed meshspline", pip.stdout)

            code = ("import importlib.metadata, meshspline as ms, sys; print(ms.__file__); "
                    "print(importlib.metadata.version('meshspline')); "
                    "print(len(ms.build(ms.read_mesh(sys.argv[1]), method='g2')))")
            out = subprocess.run([python, "-c", code, str(CUBE)], env=environment, check=True,
                                 capture_output=True, text=True, cwd=root).stdout.split()
            package = pathlib.Path(out[0]).parent
            self.assertTrue(package.is_relative_to(venv), package)
            self.assertEqual(sorted(p.name.split(".")[0] for p in package.iterdir()
                                    if p.is_file()), ["__init__", "_meshspline", "batch"])
            version = subprocess.run([os.environ["MESHSPLINE_CLI"], "--version"], check=True,
                                     capture_output=True, text=True).stdout
            self.assertEqual(version.split(), ["meshspline", out[1]])  # setup.py's version
            self.assertEqual(out[2], "6")
            usage = subprocess.run([python, "-m", "meshspline.batch", "--help"], env=environment,
                                   check=True, capture_output=True, text=True, cwd=root).stdout
            self.assertIn("usage: python3 -m meshspline.batch", usage)


if __name__ == "__main__":
    unittest.main()
