"""The native parameter and metric tables (params.def, metrics.def) are the only lists of them:
every interface derived or written from them agrees."""
import ast
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

import semcollapse as sc
from semcollapse import _core

REPO = Path(__file__).resolve().parents[2]
STUB_TYPES = {bool: "bool", int: "int", float: "float"}


def stub_tree():
    return ast.parse((REPO / "python" / "semcollapse" / "_core.pyi").read_text())


def stub_class_fields(name):
    cls = next(node for node in stub_tree().body if isinstance(node, ast.ClassDef) and node.name == name)
    return [(node.target.id, ast.unparse(node.annotation)) for node in cls.body
            if isinstance(node, ast.AnnAssign) and not node.target.id.startswith("_")]


def stub_literals():
    """The stub's aliases of Literal types: name -> their values, in order."""
    literals = {}
    for node in stub_tree().body:
        if (isinstance(node, ast.Assign) and isinstance(node.value, ast.Subscript)
                and ast.unparse(node.value.value) == "Literal"):
            values = node.value.slice.elts if isinstance(node.value.slice, ast.Tuple) else [node.value.slice]
            literals[node.targets[0].id] = tuple(v.value for v in values)
    return literals


def test_table_rows_are_the_params_fields_in_order():
    table = sc.Params.table()
    assert [row.name for row in table] == list(_core.Params._fields) == list(sc.Params().as_dict())
    assert all(row.help and row.label and row.option.startswith("--") for row in table)
    assert len({row.option for row in table}) == len(table)


def test_stubs_list_every_param_with_its_type():
    """Numbers and switches by their type; an enum by a Literal alias of exactly its choices."""
    defaults, literals = sc.Params(), stub_literals()
    rows = {row.name: row for row in sc.Params.table()}
    fields = stub_class_fields("Params")
    assert [name for name, _ in fields] == list(_core.Params._fields)
    for name, annotation in fields:
        if rows[name].choices:
            assert literals.get(annotation) == rows[name].choices, name
        else:
            assert annotation == STUB_TYPES[type(getattr(defaults, name))], name


def test_enum_params_take_exactly_their_choices():
    enums = [row for row in sc.Params.table() if row.choices]
    assert {row.name for row in enums} >= {"boundaries", "occupancy"}
    for row in enums:
        assert getattr(sc.Params(), row.name) in row.choices
        for choice in row.choices:
            assert getattr(sc.Params(**{row.name: choice}), row.name) == choice
        with pytest.raises(ValueError, match=row.name):
            sc.Params(**{row.name: "no such choice"})


def test_python_docs_come_from_the_table():
    for row in sc.Params.table():
        assert getattr(sc.Params, row.name).__doc__.startswith(row.help.rstrip(".")), row.name


def test_cli_help_shows_every_param_option_under_its_group(cli):
    text = subprocess.run([str(cli), "simplify", "--help"], capture_output=True, text=True, timeout=60).stdout
    sections = dict(re.findall(r"^(\S[^\n]*):\n((?:  [^\n]*\n)+)", text, re.MULTILINE))
    for row in sc.Params.table():
        assert re.search(rf"^  {re.escape(row.option)}\b", sections[row.group], re.MULTILINE), row.option


def test_cli_options_set_the_fields(cli, tmp_path, plane):
    """Each value option reaches its field: a wrong value is refused naming the field's own check."""
    mesh, points = tmp_path / "m.ply", tmp_path / "p.ply"
    sc.write_mesh(mesh, plane.vertices, plane.faces, np.zeros(len(plane.faces), dtype=np.int32))
    sc.write_points(points, plane.points, plane.labels)
    for option, field in [("--alpha", "alpha"), ("--svm-max-error", "svm_max_error"), ("--threads", "threads")]:
        run = subprocess.run([str(cli), "simplify", mesh, points, "-o", tmp_path / "r.ply", "--edges", "50", option, "-3"],
                             capture_output=True, text=True, timeout=60)
        assert run.returncode == 2 and field in run.stderr, run.stderr


def test_metrics_record_follows_the_native_table():
    assert [f for f in sc.Metrics.__dataclass_fields__] == list(_core.metric_fields)
    assert stub_class_fields("Params")  # the stub parser works on this file


def test_one_version_everywhere(cli):
    out = subprocess.run([str(cli), "--version"], capture_output=True, text=True, timeout=60).stdout
    assert out.split() == ["semcollapse", sc.__version__]
    project = re.search(r"project\(semcollapse VERSION (\S+)", (REPO / "CMakeLists.txt").read_text())[1]
    assert sc.__version__ == project
    # Blender reads the add-on's version as literals (bl_info, the manifest): they must say the same.
    addon = REPO / "addon" / "semcollapse_blender"
    bl_info = re.search(r'"version": \((\d+), (\d+), (\d+)\)', (addon / "__init__.py").read_text())
    assert ".".join(bl_info.groups()) == project
    assert re.search(r'^version = "(\S+)"', (addon / "blender_manifest.toml").read_text(), re.M)[1] == project
