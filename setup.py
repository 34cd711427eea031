# SPDX-License-Identifier: MIT
"""Builds the extension pdem._pdem with CMake for `pip install .` (pyproject.toml).

The CMake build runs in setuptools' temporary folder (under build-python/),
for the Python that runs pip. PDEM_CMAKE_BUILD_DIR names a configured pdem
build tree to take the extension from instead (its target pdem_python is
brought up to date there), as the tests do to skip a second build.
"""
import glob
import os
import re
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


def version():
    with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as cmake_lists:
        return re.search(r"project\(pdem VERSION ([0-9.]+)", cmake_lists.read()).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.environ.get("PDEM_CMAKE_BUILD_DIR")
        if not build_dir:
            build_dir = os.path.join(os.path.abspath(self.build_temp), "cmake")
            subprocess.run(["cmake", "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                            "-DBUILD_TESTING=OFF", "-DPDEM_BUILD_BENCH=OFF",
                            f"-DPython3_EXECUTABLE={sys.executable}"], check=True)
        subprocess.run(["cmake", "--build", build_dir, "--target", "pdem_python", "-j", str(os.cpu_count() or 1)],
                       check=True)
        # The extension of this Python's ABI (a build tree of another Python has another suffix).
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        built = glob.glob(os.path.join(build_dir, "python", "pdem", "_pdem" + suffix))
        if len(built) != 1:
            raise RuntimeError(f"pdem: no extension _pdem{suffix} for this Python ({sys.executable}) in "
                               f"{build_dir}/python/pdem")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)
        # The scenes, found by name (pdem.scenes()).
        scenes = os.path.join(os.path.dirname(target), "scenes")
        os.makedirs(scenes, exist_ok=True)
        for scene in glob.glob(os.path.join(ROOT, "scenes", "*.toml")):
            shutil.copyfile(scene, os.path.join(scenes, os.path.basename(scene)))


os.makedirs(os.path.join(ROOT, "build-python"), exist_ok=True)  # egg_base, which setuptools wants made
setup(
    version=version(),
    packages=["pdem"],
    package_dir={"pdem": "python/pdem"},
    ext_modules=[Extension("pdem._pdem", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": "build-python"}, "egg_info": {"egg_base": "build-python"}},
    zip_safe=False,
)
