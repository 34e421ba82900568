"""The include-rule script (scripts/check_layers.py): it passes on this checkout and fails,
naming the file, on a small tree with each kind of wrong include."""
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "check_layers.py"


def run(root):
    return subprocess.run([sys.executable, SCRIPT, root], capture_output=True, text=True)


def tree(tmp_path, files):
    """A project tree with a public header, a mesh/ and a collapse/ unit, plus `files`."""
    base = {
        "native/include/semcollapse/mesh.hpp": "#pragma once\n#include <vector>\n#include <Eigen/Core>\n",
        "native/include/semcollapse/io.hpp": '#pragma once\n#include "mesh.hpp"\n',
        "native/src/mesh/geometry.hpp": '#pragma once\n#include "semcollapse/mesh.hpp"\n',
        "native/src/collapse/star.hpp": '#pragma once\n#include "mesh/geometry.hpp"\n#include <OpenMesh/Core/Mesh/TriMeshT.hh>\n',
        "native/src/pipeline.cpp": '#include "collapse/star.hpp"\n',
        "native/cli/main.cpp": '#include "semcollapse/io.hpp"\n#include "georef.hpp"\n',
        "native/cli/georef.hpp": "#pragma once\n",
    }
    base.update(files)
    for name, text in base.items():
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return tmp_path


def test_this_checkout_follows_the_rules():
    result = run(ROOT)
    assert result.returncode == 0, result.stdout


def test_a_tree_that_follows_the_rules_passes(tmp_path):
    result = run(tree(tmp_path, {}))
    assert result.returncode == 0, result.stdout


@pytest.mark.parametrize("name, text, complaint", [
    # up the layers: mesh/ below collapse/
    ("native/src/mesh/adjacency.hpp", '#include "collapse/star.hpp"\n', "mesh/ may not include collapse/"),
    # a path not written from the src root
    ("native/src/collapse/loop.cpp", '#include "star.hpp"\n', "written from its root"),
    # a folder the rules do not know
    ("native/src/misc/util.hpp", "#pragma once\n", "is not a layer"),
    # a public header leaking an internal one, or a library other than Eigen
    ("native/include/semcollapse/pipeline.hpp", '#include "mesh/geometry.hpp"\n', "which is not public"),
    ("native/include/semcollapse/pipeline.hpp", "#include <OpenMesh/Core/Mesh/TriMeshT.hh>\n", "public header includes <OpenMesh"),
    # the CLI, the bindings and the fuzz targets see public headers only
    ("native/python/bindings.cpp", '#include "collapse/star.hpp"\n', "is not a public header"),
    ("fuzz/fuzz_ply.cpp", '#include "../native/src/mesh/geometry.hpp"\n', "is not a public header"),
])
def test_a_wrong_include_fails_naming_the_file(tmp_path, name, text, complaint):
    result = run(tree(tmp_path, {name: text}))
    assert result.returncode == 1
    assert name in result.stdout and complaint in result.stdout, result.stdout
