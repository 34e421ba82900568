"""The package inside Debian's Blender (it embeds the system Python 3.11 and its numpy)."""

import shutil
import subprocess

import pytest

SCRIPT = """
import sys
sys.path.insert(0, {path!r})
import numpy as np
import semcollapse as sc
square = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float)
labels = sc.label_faces(square, [[0, 1, 2], [0, 2, 3]], [[0.8, 0.2, 0], [0.2, 0.8, 0]], [5, 7])
assert labels.tolist() == [5, 7], labels
print("semcollapse", sc.__version__, "in Blender")
"""


def test_imports_and_runs_in_blender(build_dir, tmp_path):
    blender = shutil.which("blender", path="/usr/bin")
    if blender is None:
        pytest.skip("Blender is not installed (/usr/bin/blender)")
    env = {"PATH": "/usr/bin:/bin", "HOME": str(tmp_path),
           "BLENDER_USER_SCRIPTS": str(tmp_path / "scripts"), "BLENDER_USER_CONFIG": str(tmp_path / "config")}
    run = subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python-expr",
                          SCRIPT.format(path=str(build_dir / "python"))],
                         capture_output=True, text=True, timeout=300, env=env)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "semcollapse" in run.stdout and "in Blender" in run.stdout
