"""Parameter declaration with full descriptors.

Every node declares its parameters from a table of :class:`Param`: description, type, range and
read-only flag all go into the ``ParameterDescriptor`` (so ``ros2 param describe`` shows them), and
an out-of-range value is refused at start with one line naming the parameter and its range. A
parameter that sets a field of a core config dataclass takes its default, range and description
from that field (:meth:`Param.from_field`), so they are written once, in the core. A node reads
its parameters once into a frozen config dataclass whose ``__post_init__`` holds each field to
the range of its parameter (:func:`check_fields`), and builds it with :func:`build`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.exceptions import InvalidParameterValueException


#: rclpy's tolerance at the ends of a floating-point range (``Node.PARAM_REL_TOL``).
REL_TOL = 1e-6


class ParameterError(ValueError):
    """A parameter value a node cannot start with."""


@dataclass(frozen=True)
class Param:
    name: str
    default: object
    description: str
    range: tuple | None = None  # (lo, hi)
    choices: tuple | None = None  # for strings
    read_only: bool = True
    open: tuple[bool, bool] = (False, False)  # range ends excluded (checked after declaring)

    @classmethod
    def from_field(cls, config_cls, field: str, name: str | None = None, **overrides) -> Param:
        """The parameter ``name`` (default: the field's name) that sets ``config_cls.field``,
        with the field's default, range and description (a ``spec`` field of the core)."""
        f = {f.name: f for f in dataclasses.fields(config_cls)}[field]
        kw = {
            "default": f.default,
            "description": f.metadata["description"],
            "range": f.metadata["range"],
            "open": f.metadata["open"],
        }
        kw.update(overrides)
        return cls(name or field, **kw)

    def allows(self, value) -> bool:
        """False for a NaN, a value at an open end of the range (the descriptor's range is
        inclusive, so ROS lets those through) or one outside the range (as ROS judges it: a float
        within ``REL_TOL`` of an end is at that end)."""
        if self.range is None or isinstance(value, (bool, str, list, tuple)):
            return True
        (lo, hi), (lo_open, hi_open) = self.range, self.open
        if math.isnan(value) or (lo_open and value == lo) or (hi_open and value == hi):
            return False
        if isinstance(value, int):
            return lo <= value <= hi
        return lo <= value <= hi or any(
            math.isclose(value, end, rel_tol=REL_TOL) for end in (lo, hi)
        )

    def check(self, value) -> None:
        """ValueError naming the parameter, ``value`` and the range or the choices when ``value``
        is outside them."""
        if not self.allows(value):
            raise ValueError(self.out_of_range(value))
        if self.choices and value not in self.choices:
            raise ValueError(
                f"parameter '{self.name}' = {value!r} is not one of "
                f"{self.describe_range()} ({self.description})"
            )

    def out_of_range(self, value) -> str:
        return (f"parameter '{self.name}' = {value} is out of range {self.describe_range()} "
                f"({self.description})")  # fmt: skip

    def descriptor(self) -> ParameterDescriptor:
        d = ParameterDescriptor(description=self.description, read_only=self.read_only)
        if self.range is not None:
            lo, hi = self.range
            if isinstance(self.default, bool):
                pass
            elif isinstance(self.default, int):
                d.integer_range = [IntegerRange(from_value=int(lo), to_value=int(hi), step=0)]
            else:
                d.floating_point_range = [
                    FloatingPointRange(from_value=float(lo), to_value=float(hi), step=0.0)
                ]
        if self.choices:
            d.additional_constraints = "one of: " + ", ".join(map(str, self.choices))
        return d

    def describe_range(self) -> str:
        if self.range is not None:
            (lo, hi), (lo_open, hi_open) = self.range, self.open
            return f"{'(' if lo_open else '['}{lo}, {hi}{')' if hi_open else ']'}"
        if self.choices:
            return "{" + ", ".join(map(str, self.choices)) + "}"
        return "any"


def declare(node, params: list[Param]) -> dict:
    """Declare every parameter on ``node`` and return {name: value}; raises ParameterError."""
    values = {}
    for p in params:
        try:
            value = node.declare_parameter(p.name, p.default, p.descriptor()).value
        except InvalidParameterValueException:
            raise ParameterError(p.out_of_range(_override(node, p.name))) from None
        except Exception as exc:  # wrong type and the like
            raise ParameterError(
                f"parameter '{p.name}': {exc} (expected "
                f"{type(p.default).__name__} in {p.describe_range()})"
            ) from None
        try:
            p.check(value)
        except ValueError as exc:
            raise ParameterError(str(exc)) from None
        values[p.name] = value
    return values


def check_fields(config, params: list[Param]) -> None:
    """Hold each field of the dataclass ``config`` that a parameter of ``params`` sets (the one of
    the field's name) to that parameter's range or choices: ValueError naming the parameter, as
    ``declare`` does (a config's ``__post_init__``)."""
    by_name = {p.name: p for p in params}
    for f in dataclasses.fields(config):
        if f.name in by_name:
            by_name[f.name].check(getattr(config, f.name))


def _override(node, name):
    try:
        return node._parameter_overrides[name].value  # noqa: SLF001 (only for the message)
    except Exception:
        return "?"


def build(config_cls, values: dict, fields: dict[str, str] | None = None, **extra):
    """``config_cls(**{field: values[param]}, **extra)`` for ``fields`` {field: parameter name}
    (default: every field of the class that is a parameter of the same name); the core's
    ValueError becomes a ParameterError naming the parameter."""
    if fields is None:
        fields = {f.name: f.name for f in dataclasses.fields(config_cls) if f.name in values}
    try:
        return config_cls(**{f: values[n] for f, n in fields.items()}, **extra)
    except ValueError as exc:
        text = str(exc)
        for f, n in fields.items():
            if text.startswith(f"{f}="):
                text = f"parameter '{n}' = " + text[len(f) + 1 :]
        raise ParameterError(text) from None
