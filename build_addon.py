#!/usr/bin/python3
"""Builds the Blender add-on zip.

    /usr/bin/python3 build_addon.py [--build-dir build] [--out dist/semcollapse_blender.zip]

Configures and builds the CMake target _core only (seconds when up to date), then zips
addon/semcollapse_blender/ with the semcollapse package (its .py files and the compiled
_core module) vendored inside it as semcollapse_blender/semcollapse/: one copy, imported
relatively, so the add-on neither needs nor clashes with a semcollapse installed elsewhere.
"""

import argparse
import os
import subprocess
import sys
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parent
ADDON = REPO / "addon" / "semcollapse_blender"
# Blender embeds Debian's libpython 3.11: _core must be built for that interpreter.
PYTHON = "/usr/bin/python3"


def build_core(build_dir, jobs):
    """Builds _core and returns the directory of the assembled semcollapse package."""
    subprocess.run(["cmake", "-S", str(REPO), "-B", str(build_dir), f"-DPython3_EXECUTABLE={PYTHON}"],
                   check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", str(build_dir), "--target", "_core", "--parallel", str(jobs)], check=True)
    package = build_dir / "python" / "semcollapse"
    if not list(package.glob("_core*.so")):
        sys.exit(f"build_addon: the build made no _core module in {package}")
    return package


def _files(directory, keep):
    return [p for p in sorted(directory.rglob("*")) if p.is_file() and "__pycache__" not in p.parts and keep(p)]


def write_zip(out, package):
    """The add-on folder, with the package inside; written to a temporary, then renamed."""
    out.parent.mkdir(parents=True, exist_ok=True)
    partial = out.with_name(out.name + ".partial")
    with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as archive:
        for path in _files(ADDON, lambda p: p.suffix in {".py", ".toml"}):
            archive.write(path, Path(ADDON.name, path.relative_to(ADDON)))
        for path in _files(package, lambda p: p.suffix == ".py" or (p.name.startswith("_core") and p.suffix == ".so")):
            archive.write(path, Path(ADDON.name, "semcollapse", path.relative_to(package)))
    partial.replace(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build-dir", type=Path, default=REPO / "build",
                        help="CMake build directory (default: build/)")
    parser.add_argument("--out", type=Path, default=REPO / "dist" / "semcollapse_blender.zip", help="zip to write")
    parser.add_argument("--jobs", type=int, default=os.cpu_count(), help="parallel compile jobs")
    args = parser.parse_args()
    try:
        package = build_core(args.build_dir.resolve(), args.jobs)
    except subprocess.CalledProcessError as error:
        sys.exit(f"build_addon: {' '.join(error.cmd[:2])} failed (exit code {error.returncode})")
    write_zip(args.out, package)
    print(f"build_addon: wrote {args.out}")


if __name__ == "__main__":
    main()
