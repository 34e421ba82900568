#!/usr/bin/env python3
"""Checks that units stay small: no source file over 500 lines, no function over 60.

    scripts/check_sizes.py [ROOT]     ROOT: the project's top folder (default: this checkout)

Covers the core (native/src), the command-line tool (native/cli), the bindings (native/python),
the Python package (python/semcollapse) and the Blender add-on (addon/). Left out: the tests,
the libsvm port (native/src/planes/linear_svc.cpp, which follows libsvm's own functions) and
option tables (*.def). A C++ function is a definition whose body opens at the end of an
unindented line and closes with an unindented brace (the project's format); a Python function
is any def, nested ones counted within their own lines. Prints each breach; exits 1 on any.
"""
import ast
import re
import sys
from pathlib import Path

MAX_FILE_LINES = 500
MAX_FUNCTION_LINES = 60
CPP_FOLDERS = ("native/src", "native/cli", "native/python")
PY_FOLDERS = ("python/semcollapse", "addon")
EXEMPT = {"native/src/planes/linear_svc.cpp"}
CPP_NOT_A_FUNCTION = re.compile(r"^(namespace|class|struct|enum|union|extern|using|typedef|#|//|/\*|\}|template\s*<[^>]*>\s*(class|struct))")


def cpp_functions(lines):
    """(signature's first line, its number, length) of each unindented function definition: from
    its first line to the unindented brace closing it."""
    number = 0
    while number < len(lines):
        line = lines[number]
        if line[:1].isalpha() and not CPP_NOT_A_FUNCTION.match(line) and "=" not in line.split("(")[0]:
            end = number
            while end < len(lines) and not lines[end].rstrip().endswith(("{", ";", "}")) and end - number < 8:
                end += 1
            if end < len(lines) and lines[end].rstrip().endswith("{") and not lines[end].rstrip().endswith("= {"):
                close = end
                while close < len(lines) and not lines[close].startswith("}"):
                    close += 1
                yield line.strip(), number + 1, close - number + 1
                number = close
        number += 1


def py_functions(text):
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            yield node.name, node.lineno, node.end_lineno - node.lineno + 1


def main():
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[1]
    breaches = []
    sources = [(p, "cpp") for f in CPP_FOLDERS for p in sorted((root / f).rglob("*.[ch]pp"))]
    sources += [(p, "py") for f in PY_FOLDERS for p in sorted((root / f).rglob("*.py"))]
    for path, kind in sources:
        name = path.relative_to(root).as_posix()
        if name in EXEMPT:
            continue
        text = path.read_text(encoding="utf-8")
        lines = text.splitlines()
        if len(lines) > MAX_FILE_LINES:
            breaches.append(f"{name}: {len(lines)} lines (at most {MAX_FILE_LINES})")
        functions = cpp_functions(lines) if kind == "cpp" else py_functions(text)
        for function, line, length in functions:
            if length > MAX_FUNCTION_LINES:
                breaches.append(f"{name}:{line}: {function} is {length} lines (at most {MAX_FUNCTION_LINES})")
    for breach in breaches:
        print(breach)
    if breaches:
        print(f"check_sizes: {len(breaches)} unit(s) too large")
    return 1 if breaches else 0


if __name__ == "__main__":
    sys.exit(main())
