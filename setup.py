"""setuptools driving the project's CMake build (pyproject.toml; docs/install.md).

`pip install --no-build-isolation .` configures CMake in build-pip/ for this python3
(-DPython3_EXECUTABLE, -DSVP_PYTHON_INSTALL_DIR = its site-packages relative to its prefix),
builds the module, the tool, the video module and the man page (not the tests), installs them
into build-pip/stage with `cmake --install`, and hands setuptools the package (build_ext) and
the rest as data files (bin/, share/stereo-vp/, share/man/, lib/.../stereo-vp/), which pip puts
under the environment's prefix. Nothing is downloaded: CMake finds Debian's packages.
"""
import os
import re
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext
try:
    from setuptools.command.install_data import install_data
except ImportError:  # setuptools < 69 (Debian 12's 66): distutils' own, which setuptools provides
    from distutils.command.install_data import install_data

HERE = os.path.dirname(os.path.abspath(__file__))
CMAKE_BUILD = os.path.join(HERE, "build-pip")
STAGE = os.path.join(CMAKE_BUILD, "stage")
PY_DIR = os.path.relpath(sysconfig.get_path("platlib"), sysconfig.get_config_var("platbase"))


os.makedirs(CMAKE_BUILD, exist_ok=True)  # egg_info's folder


def version():
    with open(os.path.join(HERE, "CMakeLists.txt")) as f:
        return re.search(r"project\(stereo-vp VERSION ([0-9.]+)", f.read()).group(1)


def run(*argv):
    print("setup.py:", " ".join(argv), flush=True)
    subprocess.check_call(argv, cwd=HERE)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 2)
        run("cmake", "-S", HERE, "-B", CMAKE_BUILD, "-DCMAKE_BUILD_TYPE=Release",
            f"-DPython3_EXECUTABLE={sys.executable}", f"-DSVP_PYTHON_INSTALL_DIR={PY_DIR}",
            f"-DCMAKE_INSTALL_PREFIX={sysconfig.get_config_var('platbase')}")
        run("cmake", "--build", CMAKE_BUILD, "--parallel", jobs, "--target",
            "stereo_vp_core", "stereo-vp", "svp_video", "svp_man")
        shutil.rmtree(STAGE, ignore_errors=True)
        run("cmake", "--install", CMAKE_BUILD, "--prefix", STAGE)
        # the package as installed (its _build.py finds PREFIX/bin/stereo-vp), over build_py's copy
        pkg = os.path.join(STAGE, PY_DIR, "stereo_vp")
        dest = os.path.dirname(self.get_ext_fullpath(ext.name))
        shutil.copytree(pkg, dest, dirs_exist_ok=True)


class StageData(install_data):
    """Everything cmake --install put outside the Python package, under the environment's prefix."""

    def run(self):
        files = {}
        for top, _, names in os.walk(STAGE):
            for n in names:
                path = os.path.join(top, n)
                if os.path.commonpath([path, os.path.join(STAGE, PY_DIR)]) == os.path.join(STAGE, PY_DIR):
                    continue
                files.setdefault(os.path.relpath(top, STAGE), []).append(path)
        self.data_files = sorted(files.items())
        super().run()
        # install_data copies without the mode: the tool keeps its executable bit
        for d, paths in self.data_files:
            for p in paths:
                if os.access(p, os.X_OK):
                    os.chmod(os.path.join(self.install_dir, d, os.path.basename(p)), 0o755)


setup(
    version=version(),
    ext_modules=[Extension("stereo_vp._core", sources=[])],
    # (a placeholder: StageData.run lists the files; without one, install_data is skipped)
    data_files=[("share/stereo-vp", [])],
    cmdclass={"build_ext": CMakeBuild, "install_data": StageData},
    options={"build": {"build_base": "build-pip/setuptools"}, "egg_info": {"egg_base": "build-pip"}},
)
