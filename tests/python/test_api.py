"""The package's public surface: what the Blender add-on and scripts code against."""

import inspect
import subprocess

import semcollapse as sc

PUBLIC = {"CancelToken", "Cancelled", "ClassTable", "Mesh", "Metrics", "Params", "PointCloud", "Result", "RunStats",
          "TileStats", "TiledResult", "__version__", "check_overlap", "evaluate", "instance_property_names",
          "label_faces", "label_property_names", "mesh_from_points", "preset_description", "preset_names",
          "read_mesh", "read_points", "sample_faces", "simplify", "simplify_tiled", "tileset_path", "write_gltf",
          "write_mesh", "write_points", "write_tileset"}


def test_exports():
    assert set(sc.__all__) == PUBLIC
    assert all(hasattr(sc, name) for name in PUBLIC)


def test_every_public_name_has_a_docstring():
    missing = []
    for name in PUBLIC - {"__version__"}:
        obj = getattr(sc, name)
        if not inspect.getdoc(obj):
            missing.append(name)
        if inspect.isclass(obj):
            for member, value in vars(obj).items():
                if not member.startswith("_") and callable(getattr(value, "__func__", value)) \
                        and not inspect.getdoc(getattr(obj, member)):
                    missing.append(f"{name}.{member}")
    assert not missing


def test_params_fields_are_documented():
    for name in sc.Params().as_dict():
        assert inspect.getdoc(getattr(sc.Params, name)), name


def test_signatures_keep_optional_arguments_keyword_only():
    parameters = inspect.signature(sc.simplify).parameters
    assert [p for p in parameters if parameters[p].kind is inspect.Parameter.POSITIONAL_OR_KEYWORD] == [
        "vertices", "faces", "points", "labels"]
    assert {"instances", "target_edges", "target_ratio", "max_cost", "params", "progress", "cancel"} <= set(parameters)


def test_version_is_the_clis(cli):
    out = subprocess.run([str(cli), "--version"], capture_output=True, text=True, timeout=60).stdout
    assert out.split() == ["semcollapse", sc.__version__]


def test_typing_files_ship_with_the_package(build_dir):
    package = build_dir / "python" / "semcollapse"
    assert (package / "py.typed").is_file() and (package / "_core.pyi").is_file()
