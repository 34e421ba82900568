"""Installing: the legacy zip (Blender 3.x) and the extension (4.2+) on each Blender, Blender's own
extension checks, the wheel in a fresh venv, and all of them without Debian's C++ libraries."""

import os
import re
import subprocess
import tomllib
import zipfile

import pytest

from blenders import BPY_VERSIONS, DEBIAN_LIBRARIES, Blender, without

BASE_LIBRARIES = {"linux-vdso.so.1", "ld-linux-x86-64.so.2", "libc.so.6", "libm.so.6", "libstdc++.so.6",
                  "libgcc_s.so.1", "libpthread.so.0", "libdl.so.2", "librt.so.1"}
"""The platform's base set: what a binary may load from outside its package."""


def test_zips_carry_the_package(legacy_zip, extension_zip, wheel):
    legacy = zipfile.ZipFile(legacy_zip).namelist()
    assert {"semcollapse_blender/__init__.py", "semcollapse_blender/blender_manifest.toml"} <= set(legacy)
    for name in ("_core\\..*\\.so", *map(re.escape, DEBIAN_LIBRARIES)):
        assert any(re.fullmatch(f"semcollapse_blender/semcollapse/{name}", n) for n in legacy), name
    assert not any("/bin/" in n for n in legacy)  # the command-line tool and its libraries stay out
    extension = zipfile.ZipFile(extension_zip)
    manifest = tomllib.loads(extension.read("blender_manifest.toml").decode())
    assert manifest["wheels"] == [f"./wheels/{wheel.name}"]
    assert extension.read(f"wheels/{wheel.name}") == wheel.read_bytes()
    assert manifest["license"] == ["SPDX:GPL-3.0-or-later"]
    metadata = zipfile.ZipFile(wheel).read("semcollapse-0.1.0.dist-info/METADATA").decode()
    assert "License-Expression: GPL-3.0-or-later" in metadata


def test_runs_without_debian_libraries(blender):
    """The installed add-on simplifies with Debian's OpenMesh (and libgomp, when this Blender
    does not load it itself) made unavailable, on the libraries that came with it."""
    hidden = blender.hideable_libraries()
    assert {os.path.basename(p).split(".so")[0] for p in hidden} >= {"libOpenMeshCore"}
    blender.script("""
        import os
        from bpy_scene import empty_scene, labeled_grid
        user = bpy.utils.user_resource('EXTENSIONS' if bpy.app.version >= (4, 2) else 'SCRIPTS')
        package = os.path.dirname(sc.__file__)
        assert package.startswith(user), (package, user)  # the add-on's copy, not the build tree's
        for op in ("simplify", "cancel", "load_preset", "reset_params", "import_points", "import_mesh",
                   "export_mesh"):
            assert hasattr(bpy.types, "SEMCOLLAPSE_OT_" + op), op
        assert bpy.types.VIEW3D_PT_semcollapse.bl_category == "Semantic"
        for menu in (bpy.types.TOPBAR_MT_file_import, bpy.types.TOPBAR_MT_file_export, bpy.types.VIEW3D_MT_object):
            assert any(f.__module__ == ADDON + ".io_ops" for f in menu.draw._draw_funcs), menu
        prefs = bpy.context.preferences.addons[ADDON].preferences
        assert prefs.bl_rna.identifier == "SemanticPreferences"

        empty_scene()
        labeled_grid(cells=8, points=500)
        bpy.context.scene.semcollapse.target_ratio = 0.5
        assert bpy.ops.semcollapse.simplify() == {'FINISHED'}
        with open("/proc/self/maps") as maps:
            loaded = {line.split()[-1] for line in maps if "libOpenMeshCore" in line}
        assert len(loaded) == 1 and all(path.startswith(package) for path in loaded), loaded
    """, hide=hidden)


@pytest.mark.parametrize("installed", BPY_VERSIONS, indirect=True, ids=lambda v: f"blender{v}")
def test_extension_passes_blender_validation(installed, tmp_path, extension_zip):
    """`blender --command extension validate`, run as bpy: the extension passes; a manifest with a
    tagline over 64 characters does not."""
    bad = tmp_path / "bad"
    bad.mkdir()
    manifest = zipfile.ZipFile(extension_zip).read("blender_manifest.toml").decode()
    (bad / "blender_manifest.toml").write_text(re.sub(r'(?m)^tagline = .*$', f'tagline = "{"x" * 65}"', manifest))
    (bad / "__init__.py").write_text("")
    blender = Blender(installed.version, installed.home, tmp_path)
    proc = blender.script(f"""
        import os, sys
        import bpy
        sys.path.insert(0, os.path.join(bpy.utils.system_resource('SCRIPTS'), "addons_core"))
        from bl_pkg import bl_extension_cli  # what `blender --command extension` runs
        assert bl_extension_cli.cli_extension_handler(["validate", {str(extension_zip)!r}]) == 0
        assert bl_extension_cli.cli_extension_handler(["validate", {str(bad)!r}]) != 0
    """, prelude=False)
    assert f'Success parsing TOML in "{extension_zip}"' in proc.stdout
    assert "a value no longer than 64 characters expected, found 65" in proc.stdout + proc.stderr


def _without_native(zip_path, out):
    """A copy of an add-on zip without the native package: no vendored _core, no wheel."""
    with zipfile.ZipFile(zip_path) as source, zipfile.ZipFile(out, "w") as copy:
        for info in source.infolist():
            if "/_core." in info.filename or info.filename.startswith("wheels/"):
                continue
            data = source.read(info)
            if info.filename == "blender_manifest.toml":
                data = re.sub(rb"(?m)^wheels = .*\n", b"", data)
            copy.writestr(info, data)
    return out


def test_missing_native_module_is_one_message(installed, tmp_path, legacy_zip, extension_zip):
    blender = Blender(installed.version, tmp_path / "home", tmp_path)
    broken = _without_native(extension_zip if blender.is_module else legacy_zip, tmp_path / "broken.zip")
    proc = blender.script(f"""
        import bpy
        import addon_utils
        if bpy.app.version < (4, 2):
            bpy.ops.preferences.addon_install(filepath={str(broken)!r})
        else:
            bpy.ops.extensions.package_install_files(filepath={str(broken)!r}, repo="user_default",
                                                     enable_on_install=False)
        addon_utils.enable({blender.module!r}, default_set=True)
        assert not hasattr(bpy.types, "SEMCOLLAPSE_OT_simplify")
        prefs = bpy.context.preferences.addons[{blender.module!r}].preferences
        assert prefs.bl_rna.identifier == "SemanticPreferences"  # which show the message
    """, prelude=False)
    output = proc.stdout + proc.stderr
    assert output.count("Semantic Edge Collapse cannot load its native module") == 1, output[-3000:]
    assert "It needs CPython 3.11 on Linux x86-64; this Blender runs Python 3.11" in output
    assert "Traceback" not in output, output[-3000:]


def test_wheel_installs_in_a_fresh_venv(tmp_path, wheel):
    venv = tmp_path / "venv"
    subprocess.run(["/usr/bin/python3", "-m", "venv", str(venv)], check=True)
    subprocess.run([str(venv / "bin" / "python"), "-m", "pip", "install", "-q", "--disable-pip-version-check",
                    str(wheel), "numpy==1.26.4"], check=True)
    package = venv / "lib" / "python3.11" / "site-packages" / "semcollapse"
    tool = package / "bin" / "semcollapse"
    bundled = sorted(package.rglob("lib*.so*"))
    assert {p.name for p in bundled if p.parent == package} == set(DEBIAN_LIBRARIES)  # _core's
    for binary in [*package.glob("_core*.so"), tool]:  # ldd lists each one's whole tree as the loader finds it
        for line in subprocess.run(["ldd", str(binary)], capture_output=True, text=True, check=True).stdout.splitlines():
            name, _, path = line.strip().partition(" => ")
            path = path.split(" (")[0]
            assert os.path.basename(name.split(" (")[0]) in BASE_LIBRARIES or path.startswith(str(package)), line

    # The console entry point; then, with the system's copies of what the package bundles hidden,
    # the tool itself and the module.
    proc = subprocess.run([str(venv / "bin" / "semcollapse"), "--version"], capture_output=True, text=True)
    assert proc.returncode == 0 and proc.stdout.strip() == "semcollapse 0.1.0", proc.stdout + proc.stderr
    system = [os.path.realpath(f"/usr/lib/x86_64-linux-gnu/{p.name}") for p in bundled
              if os.path.exists(f"/usr/lib/x86_64-linux-gnu/{p.name}")]
    debian = [os.path.realpath(f"/usr/lib/x86_64-linux-gnu/{name}") for name in DEBIAN_LIBRARIES]
    check = ("import numpy as np, semcollapse as sc; "
             "print(sc.label_faces(np.eye(3), [[0, 1, 2]], [[0.3, 0.3, 0]], [5]).tolist())")
    for hidden, command, expected in ((system, [str(tool), "--version"], "semcollapse 0.1.0"),
                                      (debian, [str(venv / "bin" / "python"), "-c", check], "[5]")):
        proc = subprocess.run(without(hidden, command), capture_output=True, text=True, timeout=120)
        assert proc.returncode == 0 and expected in proc.stdout, proc.stdout + proc.stderr
