"""`pip install .`: builds the extension formation._formation with the project's CMake (the target
_formation only, with formation_core; no GUI, tests or benchmarks) and installs the package formation
from python/formation with it. The version is project()'s in CMakeLists.txt.

Environment: FD_CMAKE_ARGS (more configure options, as in scripts/setup.sh), FD_PIP_BUILD_DIR (the CMake build
directory, default build-pip/cmake), CMAKE_BUILD_PARALLEL_LEVEL (default 2). ccache is used when found.
See docs/python.md."""

import os
import re
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))


def project_version():
    with open(os.path.join(HERE, "CMakeLists.txt")) as f:
        m = re.search(r"project\(\s*FormationDesigner\s+VERSION\s+([0-9.]+)", f.read())
    if not m:
        raise RuntimeError("CMakeLists.txt: no project(FormationDesigner VERSION ...)")
    return m.group(1)


class CMakeBuild(build_ext):
    """Configures the project, builds _formation and copies it (and _version.py) into the package."""

    def build_extension(self, ext):
        build_dir = os.path.abspath(os.environ.get("FD_PIP_BUILD_DIR", os.path.join(HERE, "build-pip", "cmake")))
        os.makedirs(build_dir, exist_ok=True)
        args = ["-S", HERE, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release", "-DFD_BUILD_GUI=OFF",
                "-DFD_BUILD_TESTS=OFF", "-DFD_BUILD_BENCH=OFF", "-DFD_BUILD_PYTHON=ON",
                f"-DPython3_EXECUTABLE={sys.executable}"]
        if shutil.which("ccache"):
            args.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        args += shlex.split(os.environ.get("FD_CMAKE_ARGS", ""))
        subprocess.run(["cmake", *args], check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        subprocess.run(["cmake", "--build", build_dir, "--target", "_formation", "-j", jobs], check=True)
        built = os.path.join(build_dir, "python", "formation")
        so = [f for f in os.listdir(built) if f.startswith("_formation") and f.endswith(".so")]
        if len(so) != 1:
            raise RuntimeError(f"{built}: expected one _formation*.so, found {so}")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(os.path.join(built, so[0]), target)
        shutil.copyfile(os.path.join(built, "_version.py"), os.path.join(os.path.dirname(target), "_version.py"))


setup(
    name="formation-designer",
    version=project_version(),
    description="Leader-follower formations with discrete-valued inputs (Izumi & Xin, 2023): "
                "simulation and analysis",
    packages=["formation"],
    package_dir={"formation": "python/formation"},
    package_data={"formation": ["py.typed", "_formation.pyi"]},
    ext_modules=[Extension("formation._formation", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    python_requires=">=3.9",
    install_requires=["numpy"],
    options={"build": {"build_base": os.path.join("build-pip", "setuptools")}},
    zip_safe=False,
)
