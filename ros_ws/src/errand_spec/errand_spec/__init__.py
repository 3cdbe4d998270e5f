"""The conventions office_sim and errand share: dataclass fields that carry their range and
description (this module), and the robot's command and event codes (:mod:`errand_spec.codes`).

A field made with :func:`spec` carries ``metadata`` {"range": (lo, hi), "open": (lo_open, hi_open),
"description": ...}; :func:`check_fields` validates an instance against it. The ROS layer
declares its parameters from the same metadata
(``errand_ros.params.descriptors.Param.from_field``), so each range is written once, beside the
field.

This package serves office_sim and errand (``from errand_spec import spec, check_fields``): the
two may not import each other, and the convention must be the same in both. It imports nothing
but the standard library.
"""

from __future__ import annotations

import dataclasses
from dataclasses import field


def spec(default, lo, hi, description: str, *, lo_open: bool = False, hi_open: bool = False):
    """A dataclass field with a range [lo, hi] (either end open) and a description."""
    meta = {"range": (lo, hi), "open": (lo_open, hi_open), "description": description}
    return field(default=default, metadata=meta)


def range_text(f: dataclasses.Field) -> str:
    (lo, hi), (lo_open, hi_open) = f.metadata["range"], f.metadata["open"]
    return f"{'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"


def field_problem(f: dataclasses.Field, value) -> str:
    """Why ``value`` is not allowed for field ``f`` ("" when it is)."""
    (lo, hi), (lo_open, hi_open) = f.metadata["range"], f.metadata["open"]
    try:
        ok = (lo < value if lo_open else lo <= value) and (value < hi if hi_open else value <= hi)
    except TypeError:
        ok = False
    return "" if ok else f"{value} is out of range {range_text(f)}"


def check_fields(obj) -> None:
    """ValueError naming the first field of ``obj`` outside its range."""
    for f in dataclasses.fields(obj):
        if "range" in f.metadata:
            problem = field_problem(f, getattr(obj, f.name))
            if problem:
                raise ValueError(f"{f.name}={problem}")
