"""Parameter declaration with full descriptors.

Every node declares its parameters from a table of :class:`Param`: description, type, range and
read-only flag all go into the ``ParameterDescriptor`` (so ``ros2 param describe`` shows them), and
an out-of-range value is refused at start with one line naming the parameter and its range. A
parameter that sets a field of a core config dataclass takes its default, range and description
from that field (:meth:`Param.from_field`), so they are written once, in the core.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.exceptions import InvalidParameterValueException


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
        """False for a NaN or a value at an open end of the range (the descriptor's range is
        inclusive, so ROS lets those through)."""
        if self.range is None or isinstance(value, (bool, str, list)):
            return True
        (lo, hi), (lo_open, hi_open) = self.range, self.open
        return not (math.isnan(value) or (lo_open and value == lo) or (hi_open and value == hi))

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
            given = _override(node, p.name)
            raise ParameterError(
                f"parameter '{p.name}' = {given} is out of range "
                f"{p.describe_range()} ({p.description})"
            ) from None
        except Exception as exc:  # wrong type and the like
            raise ParameterError(
                f"parameter '{p.name}': {exc} (expected "
                f"{type(p.default).__name__} in {p.describe_range()})"
            ) from None
        if not p.allows(value):
            raise ParameterError(
                f"parameter '{p.name}' = {value} is out of range "
                f"{p.describe_range()} ({p.description})"
            )
        if p.choices and value not in p.choices:
            raise ParameterError(
                f"parameter '{p.name}' = {value!r} is not one of "
                f"{p.describe_range()} ({p.description})"
            )
        values[p.name] = value
    return values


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
