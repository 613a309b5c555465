"""`cmake --install --component python` into a scratch DESTDIR: the module lands in the folder
the install rule names (/usr/bin/python3's platlib unless MESHSPLINE_PYTHON_INSTALL_DIR says
otherwise), and a fresh interpreter imports it from there and builds with it. Run by ctest with
CMAKE_COMMAND, MESHSPLINE_BUILD_DIR, MESHSPLINE_PYTHON_PLATLIB, MESHSPLINE_PYTHON_INSTALL_DIR and
MESHSPLINE_TEST_DATA."""

import os
import pathlib
import subprocess
import sys
import sysconfig
import tempfile
import unittest

CUBE = pathlib.Path(os.environ["MESHSPLINE_TEST_DATA"]) / "corpus" / "generated" / "cube.obj"


class InstallTest(unittest.TestCase):
    def test_installed_module_imports_from_the_python_site_folder(self):
        # The default the install rule found is the interpreter's own site folder.
        self.assertEqual(os.environ["MESHSPLINE_PYTHON_PLATLIB"], sysconfig.get_path("platlib"))
        destination = pathlib.Path(os.environ["MESHSPLINE_PYTHON_INSTALL_DIR"])
        with tempfile.TemporaryDirectory() as root:
            environment = dict(os.environ, DESTDIR=root)
            subprocess.run([os.environ["CMAKE_COMMAND"], "--install", os.environ["MESHSPLINE_BUILD_DIR"],
                            "--component", "python"], check=True, env=environment,
                           capture_output=True)
            installed = sorted(pathlib.Path(root).rglob("meshspline*.so"))
            self.assertEqual(len(installed), 1, installed)
            if destination.is_absolute():
                self.assertEqual(installed[0].parent, pathlib.Path(root + str(destination)))
            code = ("import meshspline as ms, sys; "
                    "print(ms.__file__); "
                    "print(ms.build(ms.read_mesh(sys.argv[1]), method='g2').patch_count)")
            out = subprocess.run([sys.executable, "-s", "-c", code, str(CUBE)], check=True,
                                 capture_output=True, text=True,
                                 env={"PYTHONPATH": str(installed[0].parent)}).stdout.split()
            self.assertEqual(out, [str(installed[0]), "6"])


if __name__ == "__main__":
    unittest.main()
