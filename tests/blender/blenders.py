"""The Blenders the add-on tests run on, and how to run a script in each (fixtures: conftest.py)."""

import os
import shlex
import subprocess
import textwrap
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
BUILD = Path(os.environ.get("SEMCOLLAPSE_BUILD", REPO / "build")).resolve()
DEBIAN_BLENDER = Path("/usr/bin/blender")
ADDON = "semcollapse_blender"
EXAMPLE = REPO / "examples" / "data"
TIMEOUT = 900

DEBIAN_LIBRARIES = ("libOpenMeshCore.so.9.0", "libgomp.so.1", "libtinyobjloader_double.so.2rc10", "libtinygltf.so.2d",
                    "libstb.so.0", "libqhull_r.so.8.0")
"""The Debian libraries the native module links (packages libopenmesh9.0, libgomp1, libtinyobjloader2rc10,
libtinygltf2d, libstb0, libqhull-r8.0)."""
BPY_VERSIONS = sorted(p.stem.removeprefix("requirements-bpy-") for p in REPO.glob("requirements-bpy-*.txt"))
BLENDERS = ["3.4", *BPY_VERSIONS]
"""Debian's Blender, then each bpy release."""

# Prepended to every test script run inside Blender: enables the add-on; addon(name) is its
# submodule name, sc the semcollapse package it runs on.
_PRELUDE = """
import importlib, sys
sys.path.insert(0, {here!r})
import bpy
import addon_utils  # after bpy: Blender as a module provides it from there
ADDON = {module!r}
addon_utils.enable(ADDON, default_set=True)
assert hasattr(bpy.types, "SEMCOLLAPSE_OT_simplify"), "the add-on is not enabled"
addon = lambda name: importlib.import_module(ADDON + "." + name)
sc = addon("native").sc
"""


# Blender 4.2 as a module crashes in its exit handlers after a glTF export (it frees Python classes
# once Python has shut down; 4.5 does not): a script that got to its end leaves directly.
_EXIT = """
import os, sys
sys.stdout.flush(), sys.stderr.flush()
os._exit(0)
"""


def without(libraries, command):
    """command in a mount namespace where the library files read as empty (as if not installed)."""
    if subprocess.run(["unshare", "--map-root-user", "--mount", "true"], capture_output=True).returncode:
        pytest.skip("unshare --map-root-user --mount is not permitted here: cannot hide Debian's libraries")
    mounts = " && ".join(f"mount --bind /dev/null {shlex.quote(path)}" for path in libraries)
    return ["unshare", "--map-root-user", "--mount", "sh", "-c", f'{mounts} && exec "$@"', "sh", *command]


class Blender:
    """One Blender, headless, with user scripts, config and extensions under home; test scripts go
    to work (default: home)."""

    def __init__(self, version, home, work=None):
        self.version, self.home, self.work = version, home, work or home
        if version == "3.4":
            self.program, self.module = [str(DEBIAN_BLENDER), "-b", "--factory-startup"], ADDON
            missing = None if DEBIAN_BLENDER.exists() else f"Blender is not installed at {DEBIAN_BLENDER}"
        else:
            python = REPO / f".venv-bpy-{version}" / "bin" / "python"
            self.program, self.module = [str(python)], f"bl_ext.user_default.{ADDON}"
            missing = None if python.exists() else f"{python.parent.parent} is missing: run scripts/setup.sh"
        if missing:
            pytest.skip(missing)
        self.env = {**os.environ, "BLENDER_USER_SCRIPTS": str(home / "scripts"),
                    "BLENDER_USER_CONFIG": str(home / "config"), "BLENDER_USER_EXTENSIONS": str(home / "extensions")}
        self._scripts = 0

    @property
    def is_module(self):
        return self.version != "3.4"

    def hideable_libraries(self):
        """The files of DEBIAN_LIBRARIES that this Blender does not itself load (Debian's 3.4 and
        bpy 4.2 link libgomp: a machine that runs them has it)."""
        binary = (Path(self.program[0]).parent.parent / "lib" / "python3.11" / "site-packages" / "bpy" / "__init__.so"
                  if self.is_module else DEBIAN_BLENDER)
        linked = subprocess.run(["ldd", str(binary)], capture_output=True, text=True, check=True).stdout
        return [os.path.realpath(f"/usr/lib/x86_64-linux-gnu/{name}") for name in DEBIAN_LIBRARIES
                if f"{name} =>" not in linked]

    def command(self, script, *args):
        """The command line that runs a Python script, args after "--" in sys.argv."""
        if self.is_module:
            return [*self.program, str(script), "--", *map(str, args)]
        return [*self.program, "--python-exit-code", "1", "--python", str(script), "--", *map(str, args)]

    def run(self, script, *args, check=True, hide=()):
        """Runs a script; hide: library files to make unavailable to it."""
        command = self.command(script, *args)
        proc = subprocess.run(without(hide, command) if hide else command, env=self.env,
                              capture_output=True, text=True, timeout=TIMEOUT)
        if check and proc.returncode != 0:
            pytest.fail(f"Blender {self.version} exited with {proc.returncode}:\n{proc.stdout[-6000:]}\n"
                        f"{proc.stderr[-6000:]}")
        return proc

    def script(self, code, *args, check=True, hide=(), prelude=True):
        """Runs code (with the add-on enabled, unless not prelude); a failed assert fails the test."""
        self._scripts += 1
        path = self.work / f"script{self._scripts}.py"
        path.write_text((_PRELUDE.format(here=str(HERE), module=self.module) if prelude else "")
                        + textwrap.dedent(code) + (_EXIT if self.version == "4.2" else ""))
        return self.run(path, *args, check=check, hide=hide)

    def batch(self, *args):
        return self.run(REPO / "examples" / "batch_convert.py", *args, check=False)

    def ui(self, script):
        """Runs script in Debian Blender's UI on a virtual X server; it must quit Blender itself."""
        assert not self.is_module, "bpy has no UI"
        command = ["xvfb-run", "-a", "-s", "-screen 0 1280x720x24", str(DEBIAN_BLENDER), "--factory-startup",
                   "--addons", ADDON, "--python", str(script)]
        return subprocess.run(command, env=self.env, capture_output=True, text=True, timeout=TIMEOUT)
