#!/usr/bin/env python3
"""Checks the include rules of the native code (docs/architecture.md, "Layers").

    scripts/check_layers.py [ROOT]     ROOT: the project's top folder (default: this checkout)

- native/src/ is in folders by layer; a file includes headers of its own folder and of the
  folders its folder may use (LAYERS below), written from the src root ("mesh/geometry.hpp").
  The files at the top of src/ (pipeline.cpp, metrics.cpp) may use every folder.
- The public headers (native/include/semcollapse/) include only public headers, the standard
  library and Eigen.
- The command-line tool (native/cli/), the bindings (native/python/) and the fuzz targets (fuzz/)
  include only public headers (and their own folder's headers).
Prints one line per broken rule and exits 1 when there is any, 0 otherwise.
"""
import re
import sys
from pathlib import Path

# What each folder of native/src may include besides itself, lowest layer first.
LAYERS = {
    "base": [],                                        # parameters, progress, classes, threads
    "mesh": ["base"],                                  # mesh model, geometry, adjacency, association
    "io": ["base", "mesh"],                            # file formats
    "cloud": ["base", "mesh"],                         # neighbours, label support, edge points
    "planes": ["base", "mesh"],                        # label planes: SVM, its solver, direct search
    "labels": ["base", "mesh"],                        # the labeling rule, per-face state, density
    "division": ["base", "mesh", "labels", "planes"],  # dividing faces of mixed labels (section 6)
    "collapse": ["base", "mesh", "labels", "planes"],  # the collapse loop and its policies
}
# Projects' own headers a public header, or the code outside the core, may name.
PUBLIC_PREFIX = "semcollapse/"
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)
SOURCES = ("*.hpp", "*.cpp", "*.h", "*.def")


def includes(path):
    """(line, is a <system> include, name) of each #include of the file."""
    text = path.read_text(encoding="utf-8", errors="replace")
    for match in INCLUDE.finditer(text):
        yield text.count("\n", 0, match.start()) + 1, match.group(1) == "<", match.group(2)


def files(folder):
    for pattern in SOURCES:
        yield from sorted(folder.rglob(pattern))


def standard_or_eigen(name):
    """<vector>, <cstdint>, <Eigen/Core>: the only system headers a public header may use."""
    return name.startswith("Eigen/") or re.fullmatch(r"[a-z_]+", name) is not None


def check_core(src, errors):
    for path in files(src):
        parts = path.relative_to(src).parts
        folder = parts[0] if len(parts) > 1 else None  # None: the top of src/
        if folder is not None and folder not in LAYERS:
            errors.append(f"{path}: folder '{folder}' is not a layer of scripts/check_layers.py")
            continue
        for line, system, name in includes(path):
            if system or name.startswith(PUBLIC_PREFIX):
                continue
            target = name.split("/")[0] if "/" in name else None
            if target is None or not (src / name).is_file():
                errors.append(f"{path}:{line}: \"{name}\" is not a header under src/ written from its root")
            elif folder is not None and target != folder and target not in LAYERS[folder]:
                errors.append(f"{path}:{line}: {folder}/ may not include {target}/ (\"{name}\")")


def check_public(include_dir, errors):
    for path in files(include_dir):
        for line, system, name in includes(path):
            if system and not standard_or_eigen(name):
                errors.append(f"{path}:{line}: a public header includes <{name}> (only the standard library and Eigen)")
            if not system and not (include_dir / name).is_file() and not name.startswith(PUBLIC_PREFIX):
                errors.append(f"{path}:{line}: a public header includes \"{name}\", which is not public")


def check_clients(folder, errors):
    for path in files(folder):
        for line, system, name in includes(path):
            if system or name.startswith(PUBLIC_PREFIX):
                continue
            if not (path.parent / name).is_file() or ".." in Path(name).parts:
                errors.append(f"{path}:{line}: \"{name}\" is not a public header (semcollapse/...)")


def main():
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[1]
    errors = []
    check_core(root / "native" / "src", errors)
    check_public(root / "native" / "include" / "semcollapse", errors)
    for client in (root / "native" / "cli", root / "native" / "python", root / "fuzz"):
        if client.is_dir():
            check_clients(client, errors)
    for error in errors:
        print(error)
    if errors:
        print(f"check_layers: {len(errors)} include(s) break the layer rules (docs/architecture.md)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
