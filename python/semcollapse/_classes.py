"""ClassTable: semantic class id -> name and display colour."""

from __future__ import annotations

import os
import re
from collections.abc import Mapping
from typing import Any, Sequence, Tuple, Union

from . import _core

RGB = Tuple[int, int, int]
Color = Union[Sequence[int], str]
"""[r, g, b] with integers 0-255, or "#rrggbb"."""

_HEX = re.compile(r"#[0-9a-fA-F]{6}")
_INT32_MAX = 2**31 - 1


def _id(where: str, value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not -_INT32_MAX - 1 <= value <= _INT32_MAX:
        raise ValueError(f"{where}: id must be a 32-bit integer, got {value!r}")
    return value


def _name(where: str, value: Any) -> str:
    if not isinstance(value, str) or not value:
        raise ValueError(f"{where}: name must be a non-empty string, got {value!r}")
    return value


def _color(where: str, value: Any) -> RGB:
    if isinstance(value, str) and _HEX.fullmatch(value):
        return (int(value[1:3], 16), int(value[3:5], 16), int(value[5:7], 16))
    if (isinstance(value, (list, tuple)) and len(value) == 3
            and all(isinstance(c, int) and not isinstance(c, bool) and 0 <= c <= 255 for c in value)):
        return (value[0], value[1], value[2])
    raise ValueError(f"{where}: color must be [r, g, b] with integers 0-255 or \"#rrggbb\", got {value!r}")


class ClassTable:
    """Semantic class id -> (name, (r, g, b)), for writing coloured meshes and showing legends.

    Build one from a mapping ``{id: (name, color)}`` or use a standard table:
    asprs(), sum(), generic(), named(name) or from_json(path). lookup() of an id the
    table lacks gives a generated name ("class 7") and a stable distinct colour.
    """

    __slots__ = ("_native",)

    def __init__(self, classes: Mapping[int, tuple[str, Color]] | None = None) -> None:
        entries = {}
        for key, (name, color) in (classes or {}).items():
            where = f"class {key!r}"
            entries[_id(where, key)] = (_name(where, name), _color(where, color))
        self._native = _core.ClassTable(entries)

    @classmethod
    def _wrap(cls, native: _core.ClassTable) -> ClassTable:
        table = cls.__new__(cls)
        table._native = native
        return table

    @classmethod
    def asprs(cls) -> ClassTable:
        """The ASPRS LAS 1.4 standard classes (2 ground, 6 building, ...)."""
        return cls._wrap(_core.ClassTable.asprs())

    @classmethod
    def sum(cls) -> ClassTable:
        """The SUM Helsinki semantic urban mesh classes."""
        return cls._wrap(_core.ClassTable.sum())

    @classmethod
    def generic(cls) -> ClassTable:
        """No names: every id gets a generated name and colour."""
        return cls.named("generic")

    @classmethod
    def named(cls, name: str) -> ClassTable:
        """"asprs", "sum" or "generic"; ValueError for another name."""
        return cls._wrap(_core.ClassTable.named(name))

    @classmethod
    def from_json(cls, path: str | os.PathLike[str]) -> ClassTable:
        """Reads a JSON list of {"id": int, "name": str, "color": [r, g, b] or "#rrggbb"}, optionally
        with "materials": [str, ...], "noise": bool (noise_labels()) and "merge": id (class_map()).

        Raises OSError when the file cannot be read and ValueError, naming the file and
        the entry, for anything else wrong (syntax, missing or unknown keys, duplicate ids).
        The core reads it: the command line's --classes FILE.json gives the same table.
        """
        path = os.fspath(path)
        with open(path, "rb"):  # OSError (FileNotFoundError, PermissionError, ...) as Python names it
            pass
        return cls._wrap(_core.ClassTable.from_json(path))

    @classmethod
    def load(cls, name_or_path: str | os.PathLike[str]) -> ClassTable:
        """named() for a table's name ("asprs", "sum", "generic"), from_json() for a path ending in .json."""
        name_or_path = os.fspath(name_or_path)
        return cls.from_json(name_or_path) if name_or_path.endswith(".json") else cls.named(name_or_path)

    @staticmethod
    def standard_tables() -> list[tuple[str, str, str]]:
        """(name, title, description) of each table named() knows, in the order a menu shows them."""
        return [(name, title, text) for name, title, text in _core.ClassTable.standard_tables()]

    def lookup(self, id: int) -> tuple[str, RGB]:
        """(name, (r, g, b)) of a class id."""
        return self._native.lookup(id)

    def noise_labels(self) -> tuple[int, ...]:
        """The classes marked noise, whose LAS and LAZ points read_points() leaves out (ASPRS: 7, 18)."""
        return tuple(self._native.noise_labels())

    def class_map(self) -> dict[int, int]:
        """The merges the table's classes name ("merge" in a JSON table): class -> the class it joins."""
        return dict(self._native.class_map())

    def items(self) -> list[tuple[int, str, RGB]]:
        """(id, name, (r, g, b)) of every class the table names, by increasing id."""
        return self._native.items()

    def __repr__(self) -> str:
        return f"ClassTable({len(self.items())} classes)"
