"""The semcollapse package the add-on runs on, as ``sc``.

The legacy zip (Blender 3.x) vendors it as the subpackage ``semcollapse``; the extension
(Blender 4.2+) carries it as a wheel that Blender installs, so it is the top-level ``semcollapse``.
Either way its compiled module must suit this Blender's Python: when it does not, importing this
module raises NativeModuleError with one message that says what is needed.
"""

import importlib
import importlib.util
import platform

REQUIRED = "CPython 3.11 on Linux x86-64"
"""What the compiled semcollapse._core is built for (the Python of Blender 3.4 to 5.x)."""


class NativeModuleError(ImportError):
    """The native package is missing or cannot load here; the message is for the user."""


def _load():
    vendored = f"{__package__}.semcollapse"
    name = vendored if importlib.util.find_spec(vendored) else "semcollapse"
    try:
        return importlib.import_module(name)
    except ImportError as error:
        here = f"Python {platform.python_version()} on {platform.system()} {platform.machine()}"
        raise NativeModuleError(
            f"Semantic Edge Collapse cannot load its native module ({error}). It needs {REQUIRED}; this Blender "
            f"runs {here}. Install the add-on built for it: the extension zip for Blender 4.2+, the legacy "
            "zip for 3.x (build_addon.py makes both), from the same source version.") from None


sc = _load()
