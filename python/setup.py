"""Bundles the built shared library into the package: COBRA_LIBRARY, else ../build/src/libcobra.so."""
import os
import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py


def built_library():
    candidates = [os.environ.get("COBRA_LIBRARY"), Path(__file__).resolve().parent.parent / "build" / "src" / "libcobra.so"]
    for c in candidates:
        if c and Path(c).exists():
            return Path(c).resolve()
    return None


class BuildWithLibrary(build_py):
    def run(self):
        super().run()
        library = built_library()
        if library is None:
            print("cobra: no libcobra.so found (set COBRA_LIBRARY); the package will look for it at run time")
            return
        target = Path(self.build_lib) / "cobra" / "libcobra.so"
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(library, target)


setup(cmdclass={"build_py": BuildWithLibrary})
