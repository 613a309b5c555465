"""`cmake --install --component python`: the package lands under the install prefix, in the folder
/usr/bin/python3 imports from for that prefix (its platlib relative to the scheme's data folder,
unless MESHSPLINE_PYTHON_INSTALL_DIR says otherwise), into a scratch DESTDIR or a scratch
--prefix, and a fresh interpreter imports it from there and builds with it. Run by ctest with
CMAKE_COMMAND, CMAKE_INSTALL_PREFIX, MESHSPLINE_BUILD_DIR, MESHSPLINE_PYTHON_PLATLIB,
MESHSPLINE_PYTHON_INSTALL_DIR and MESHSPLINE_TEST_DATA."""

import os
import pathlib
import subprocess
import sys
import sysconfig
import tempfile
import unittest

CUBE = pathlib.Path(os.environ["MESHSPLINE_TEST_DATA"]) / "corpus" / "generated" / "cube.obj"


def install(*arguments, environment=None):
    subprocess.run([os.environ["CMAKE_COMMAND"], "--install", os.environ["MESHSPLINE_BUILD_DIR"],
                    "--component", "python", *arguments], check=True, env=environment,
                   capture_output=True)


class InstallTest(unittest.TestCase):
    def imports_and_builds(self, extension):
        package = extension.parent
        self.assertEqual(package.name, "meshspline")
        self.assertEqual(sorted(p.name for p in package.glob("*.py")), ["__init__.py", "batch.py"])
        code = ("import meshspline as ms, sys; "
                "print(ms._meshspline.__file__); "
                "print(ms.build(ms.read_mesh(sys.argv[1]), method='g2').patch_count)")
        out = subprocess.run([sys.executable, "-s", "-c", code, str(CUBE)], check=True,
                             capture_output=True, text=True,
                             env={"PYTHONPATH": str(package.parent)}).stdout.split()
        self.assertEqual(out, [str(extension), "6"])

    def test_default_folder_is_the_interpreters_platlib_for_the_prefix(self):
        relative = os.path.relpath(sysconfig.get_path("platlib"), sysconfig.get_path("data"))
        self.assertEqual(os.environ["MESHSPLINE_PYTHON_PLATLIB"], relative)
        # Under the interpreter's own prefix (/usr/local on Debian) that is its site folder.
        self.assertEqual(pathlib.Path(sysconfig.get_path("data")) / relative,
                         pathlib.Path(sysconfig.get_path("platlib")))

    def test_installed_module_imports_from_under_the_prefix(self):
        destination = pathlib.Path(os.environ["MESHSPLINE_PYTHON_INSTALL_DIR"])
        with tempfile.TemporaryDirectory() as root:
            install(environment=dict(os.environ, DESTDIR=root))
            installed = sorted(pathlib.Path(root).rglob("_meshspline*.so"))
            self.assertEqual(len(installed), 1, installed)
            if not destination.is_absolute():
                destination = pathlib.Path(os.environ["CMAKE_INSTALL_PREFIX"]) / destination
            self.assertEqual(installed[0].parent,
                             pathlib.Path(root + str(destination)) / "meshspline")
            self.imports_and_builds(installed[0])

    def test_prefix_given_at_install_time_holds_the_module(self):
        destination = pathlib.Path(os.environ["MESHSPLINE_PYTHON_INSTALL_DIR"])
        if destination.is_absolute():
            self.skipTest("MESHSPLINE_PYTHON_INSTALL_DIR is absolute: the prefix does not apply")
        with tempfile.TemporaryDirectory() as prefix:
            install("--prefix", prefix)
            installed = sorted(pathlib.Path(prefix).rglob("_meshspline*.so"))
            self.assertEqual(installed, [pathlib.Path(prefix) / destination / "meshspline" /
                                         installed[0].name])
            self.imports_and_builds(installed[0])


if __name__ == "__main__":
    unittest.main()
