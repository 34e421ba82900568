"""Fixtures for the add-on tests: the add-on zip (built once per session) and headless Blender
runs whose user scripts and config live under each test's tmp_path.

SEMCOLLAPSE_BUILD names the CMake build directory (default: <repo>/build); the tests skip when
Blender or the compiled semcollapse._core in that directory is missing.
"""

import importlib
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

BLENDER = Path("/usr/bin/blender")
ADDON = "semcollapse_blender"
HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
BUILD = Path(os.environ.get("SEMCOLLAPSE_BUILD", REPO / "build")).resolve()
EXAMPLE = REPO / "examples" / "data"
TIMEOUT = 900
sys.path.insert(0, str(HERE))  # test modules import inputs, whatever pytest's import mode

_INSTALL = """
import bpy
bpy.ops.preferences.addon_install(filepath={zip!r})
bpy.ops.preferences.addon_enable(module={addon!r})
for name in ("SEMCOLLAPSE_OT_simplify", "SEMCOLLAPSE_OT_import_points", "VIEW3D_PT_semcollapse"):
    assert hasattr(bpy.types, name), name + " is not registered"
"""

# Prepended to every test script run inside Blender.
_PRELUDE = f"""
import sys
sys.path.insert(0, {str(HERE)!r})
import bpy
assert hasattr(bpy.types, "SEMCOLLAPSE_OT_simplify"), "the add-on is not enabled"
"""


def _package():
    return BUILD / "python" / "semcollapse"


@pytest.fixture(scope="session")
def addon_zip(tmp_path_factory):
    """dist zip built by build_addon.py from SEMCOLLAPSE_BUILD (reusing that build)."""
    if not BLENDER.exists():
        pytest.skip(f"Blender is not installed at {BLENDER}")
    if not list(_package().glob("_core*.so")):
        pytest.skip(f"semcollapse._core is not built in {BUILD} (build it or set SEMCOLLAPSE_BUILD)")
    out = tmp_path_factory.mktemp("dist") / f"{ADDON}.zip"
    proc = subprocess.run([sys.executable, str(REPO / "build_addon.py"), "--build-dir", str(BUILD), "--out", str(out)],
                          capture_output=True, text=True, timeout=TIMEOUT)
    if proc.returncode != 0:
        pytest.fail(f"build_addon.py failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return out


@pytest.fixture(scope="session")
def sc(addon_zip):
    """The semcollapse package of the build, for checks outside Blender."""
    sys.path.insert(0, str(_package().parent))
    return importlib.import_module("semcollapse")


class Blender:
    """Headless Blender runs with user scripts and config isolated under one directory."""

    def __init__(self, home):
        self.home = home
        self.env = {**os.environ, "BLENDER_USER_SCRIPTS": str(home / "scripts"),
                    "BLENDER_USER_CONFIG": str(home / "config")}
        self._scripts = 0

    def run(self, *args, check=True):
        proc = subprocess.run([str(BLENDER), "-b", "--factory-startup", *map(str, args)], env=self.env,
                              capture_output=True, text=True, timeout=TIMEOUT)
        if check and proc.returncode != 0:
            pytest.fail(f"Blender exited with {proc.returncode}:\n{proc.stdout[-6000:]}\n{proc.stderr[-6000:]}")
        return proc

    def script(self, code, *args, check=True):
        """Runs code (with the add-on enabled) in Blender; a failed assert fails the test."""
        self._scripts += 1
        path = self.home / f"script{self._scripts}.py"
        path.write_text(_PRELUDE + textwrap.dedent(code))
        return self.run("--addons", ADDON, "--python-exit-code", 1, "--python", path, "--", *args, check=check)

    def ui(self, script):
        """Runs script in Blender's UI on a virtual X server; it must quit Blender itself."""
        command = ["xvfb-run", "-a", "-s", "-screen 0 1280x720x24", str(BLENDER), "--factory-startup",
                   "--addons", ADDON, "--python", str(script)]
        return subprocess.run(command, env=self.env, capture_output=True, text=True, timeout=TIMEOUT)

    def batch(self, *args):
        return self.run("--python", REPO / "examples" / "batch_convert.py", "--", *args, check=False)


@pytest.fixture
def blender(tmp_path, addon_zip):
    """Blender with the add-on zip installed (addon_install + addon_enable) in its isolated config."""
    session = Blender(tmp_path)
    install = tmp_path / "install.py"
    install.write_text(_INSTALL.format(zip=str(addon_zip), addon=ADDON))
    session.run("--python-exit-code", 1, "--python", install)
    return session


@pytest.fixture
def example():
    """The bundled city example: (mesh, points) paths."""
    mesh, points = EXAMPLE / "city_mesh.ply", EXAMPLE / "city_points.ply"
    if not (mesh.exists() and points.exists()):
        pytest.skip("the bundled example examples/data/city_*.ply is absent")
    return mesh, points
