"""The build behind `pip install .` (pyproject.toml): CMake configures and builds the extension
meshspline._meshspline in build/pip/ (or in the configured build folder MESHSPLINE_CMAKE_BUILD_DIR
names, which then only builds what is out of date), and setuptools packages it with
python/meshspline/ (its own folders in build/pip-setuptools/). The version is the project's, from CMakeLists.txt."""

import os
import pathlib
import re
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent
# setuptools' own folders, out of the source tree and of CMake's build/.
SETUPTOOLS_BUILD = ROOT / "build" / "pip-setuptools"


def project_version():
    found = re.search(r"project\(meshspline VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text())
    return found.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("MESHSPLINE_CMAKE_BUILD_DIR") or ROOT / "build" / "pip")
        if not (build / "CMakeCache.txt").is_file():
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), "-G", "Ninja",
                            "-DCMAKE_BUILD_TYPE=Release", "-DMESHSPLINE_BUILD_TESTS=OFF",
                            "-DMESHSPLINE_BUILD_BENCH=OFF", f"-DPython3_EXECUTABLE={sys.executable}"],
                           check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "meshspline_python"], check=True)
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        built = build / "python" / "meshspline" / f"_meshspline{suffix}"
        if not built.is_file():
            sys.exit(f"setup.py: {built} was not built: {build} is configured for another Python "
                     f"than {sys.executable}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


SETUPTOOLS_BUILD.mkdir(parents=True, exist_ok=True)
setup(
    version=project_version(),
    packages=["meshspline"],
    package_dir={"": "python"},
    ext_modules=[Extension("meshspline._meshspline", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
    options={"build": {"build_base": str(SETUPTOOLS_BUILD)},
             "egg_info": {"egg_base": str(SETUPTOOLS_BUILD)}},
)
