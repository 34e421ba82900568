"""The class tables the panel offers (names and colours of the labels) and the chosen one."""

import bpy

from .native import sc

STANDARD_TABLES = tuple(sc.ClassTable.standard_tables())
"""The core's own tables: (name, title, description) of each."""
CLASS_TABLES = STANDARD_TABLES + (("file", "JSON file", "A JSON list of {\"id\", \"name\", \"color\"}"),)
"""Items of the Classes enum (scene.semcollapse.classes)."""


def class_table(settings):
    """The chosen sc.ClassTable; ValueError or OSError explain a bad JSON file."""
    if settings.classes != "file":
        return sc.ClassTable.named(settings.classes)
    if not settings.classes_file:
        raise ValueError("Classes: choose the class table's JSON file")
    path = bpy.path.abspath(settings.classes_file)
    try:
        return sc.ClassTable.from_json(path)
    except (OSError, ValueError) as error:
        raise ValueError(f"Classes: cannot read the class table JSON file {path}: {error}") from None
