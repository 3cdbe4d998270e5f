"""Parameter declaration with full descriptors.

Every node declares its parameters from a table of :class:`Param`: description, type, range and
read-only flag all go into the ``ParameterDescriptor`` (so ``ros2 param describe`` shows them), and
an out-of-range value is refused at start with one line naming the parameter and its range.
"""

from __future__ import annotations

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
    range: tuple | None = None  # (lo, hi), inclusive
    choices: tuple | None = None  # for strings
    read_only: bool = True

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
            return f"[{self.range[0]}, {self.range[1]}]"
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
