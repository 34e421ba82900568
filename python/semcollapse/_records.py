"""Shared behaviour of the package's frozen result records."""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np


class Record:
    """Mixin for frozen dataclasses: as_dict() and a repr that summarises arrays."""

    def as_dict(self) -> dict[str, Any]:
        """The fields as a plain dict (arrays are not copied)."""
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}

    def __repr__(self) -> str:
        def show(value: Any) -> str:
            if isinstance(value, np.ndarray):
                return f"array(shape={value.shape}, dtype={value.dtype})"
            return repr(value)

        fields = ", ".join(f"{name}={show(value)}" for name, value in self.as_dict().items())
        return f"{type(self).__name__}({fields})"
