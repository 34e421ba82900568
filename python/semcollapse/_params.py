"""Params: the method's weights and switches, defaults from the paper."""

from __future__ import annotations

import difflib
from typing import Any, NamedTuple

from . import _core


def _values(params: _core.Params) -> dict[str, Any]:
    return {name: getattr(params, name) for name in _core.Params._fields}


class ParamInfo(NamedTuple):
    """One row of the native parameter table (native/include/semcollapse/params.def)."""

    name: str
    group: str
    """Section of the command line's --help and of a settings panel."""
    option: str
    """Command-line option; "--no-..." turns a default-on switch off."""
    symbol: str
    """The paper's symbol, or ""."""
    label: str
    """Short title."""
    help: str
    choices: tuple[str, ...]
    """The names of an enum parameter's values (its only accepted values), else ()."""


class Params(_core.Params):
    """Every weight and switch of the method, as attributes.

    ``Params()`` holds the paper's defaults (alpha=2, beta=1, gamma=0.01, delta=0.01,
    lambda1=10, lambda2=1, lambda3=10, lambda4=1, lambda5=1e-5, lambda6=1,
    lambda7=0.01, svm_c=1e5); keyword arguments override single fields::

        Params(lambda6=0, lambda7=0)        # "without segmentation placement"
        Params.preset("without_point_cloud")

    ``boundaries`` is "label", "instance" or "both"; ``occupancy`` "auto", "paper" or "poisson"
    (see Params.table() for every such field's choices). An unknown keyword or a value
    of the wrong type is a TypeError here; an out-of-range value is a ValueError
    from validate(), which simplify() calls (it also requires a stopping criterion:
    target_edges, target_ratio or max_cost).
    """

    __slots__ = ()

    def __init__(self, **overrides: Any) -> None:
        super().__init__()
        for name, value in overrides.items():
            if name not in self._fields:
                close = difflib.get_close_matches(name, self._fields, n=1)
                hint = f" (did you mean {close[0]!r}?)" if close else ""
                raise TypeError(f"Params() got an unexpected keyword argument {name!r}{hint}")
            try:
                setattr(self, name, value)
            except TypeError:
                default = getattr(self, name)
                raise TypeError(
                    f"Params.{name}: cannot take {value!r}, expected a {type(default).__name__} "
                    f"like the default {default!r}") from None

    @staticmethod
    def table() -> tuple[ParamInfo, ...]:
        """Every field's description, in field order: what interfaces showing the parameters derive from."""
        return tuple(ParamInfo(**row) for row in _core.param_table)

    @classmethod
    def preset(cls, name: str) -> Params:
        """The parameters of a row of the paper's Table 1; "urban": its semantic weights (beta, gamma)
        a thousandth of the paper's and occupancy "poisson", for cities in metres; or "lidar": no label
        placement (lambda6 = lambda7 = 0) and no division, beta three times the paper's and
        min_occupancy 0, for airborne LiDAR (see preset_names()); ValueError for another name."""
        return cls(**_values(_core.preset(name)))

    def as_dict(self) -> dict[str, Any]:
        """Every field by name."""
        return _values(self)

    def copy(self) -> Params:
        """An independent copy."""
        return Params(**self.as_dict())

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, _core.Params):
            return NotImplemented
        return self.as_dict() == _values(other)

    def __repr__(self) -> str:
        return "Params(" + ", ".join(f"{name}={value!r}" for name, value in self.as_dict().items()) + ")"


def preset_names() -> list[str]:
    """The names accepted by Params.preset(): the paper's Table 1 rows in its order, then "urban" and "lidar"."""
    return _core.preset_names()


def preset_description(name: str) -> str:
    """One line saying what the preset `name` is, for menus; ValueError for another name."""
    return _core.preset_description(name)
