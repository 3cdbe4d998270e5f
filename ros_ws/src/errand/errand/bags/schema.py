"""Message definitions and type hashes for rosbag2 MCAP schemas, read from the ament index on disk
(``share/<pkg>/msg/<Type>.msg`` and ``.json``), no rclpy.

An action's feedback topic (``pkg/action/Name_FeedbackMessage``) is written as a message of its
goal id and ``pkg/action/Name_Feedback``, whose text is the ``.action`` file's third part
(``share/<pkg>/action/Name.action``): what a ``ros2msg`` reader needs to decode it (rosbags
resolves ``pkg/action/...`` names as they are).

rosbag2's schema data is the type's own .msg text, then for every type it depends on (depth first,
each once) a line of exactly 80 ``=``, a line ``MSG: pkg/Type`` and that type's text.
"""

from __future__ import annotations

import json
import os
import re
from functools import lru_cache
from pathlib import Path

PRIMITIVES = {
    "bool",
    "byte",
    "char",
    "float32",
    "float64",
    "int8",
    "uint8",
    "int16",
    "uint16",
    "int32",
    "uint32",
    "int64",
    "uint64",
    "string",
    "wstring",
}
SEPARATOR = "=" * 80


class SchemaError(LookupError):
    """A message type whose definition cannot be found."""


def prefixes() -> list[Path]:
    return [Path(p) for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]


#: The parts of an action, by the suffix of their type names (``Name_Goal`` ...).
ACTION_PARTS = {"_Goal": 0, "_Result": 1, "_Feedback": 2}


@lru_cache(maxsize=None)
def _find(pkg: str, name: str, suffix: str, kind: str = "msg") -> Path:
    for prefix in prefixes():
        p = prefix / "share" / pkg / kind / f"{name}{suffix}"
        if p.is_file():
            return p
    raise SchemaError(
        f"no {pkg}/{kind}/{name}{suffix} under AMENT_PREFIX_PATH "
        f"({os.environ.get('AMENT_PREFIX_PATH', '')!r})"
    )


def split_type(type_name: str) -> tuple[str, str]:
    """'pkg/msg/Type', 'pkg/action/Type' or 'pkg/Type' -> ('pkg', 'Type')."""
    parts = type_name.split("/")
    if len(parts) == 3 and parts[1] in ("msg", "action"):
        return parts[0], parts[2]
    if len(parts) == 2:
        return parts[0], parts[1]
    raise SchemaError(f"not a message type name: '{type_name}'")


def _action_part(pkg: str, name: str) -> str | None:
    """The text of an action's part ``name`` (``Name_Goal``, ``_Result``, ``_Feedback``,
    ``_FeedbackMessage``), or None when ``name`` is no part of an action of ``pkg``."""
    action, _, part = name.rpartition("_")
    if not action or f"_{part}" not in (*ACTION_PARTS, "_FeedbackMessage"):
        return None
    try:
        text = _find(pkg, action, ".action", "action").read_text()
    except SchemaError:
        return None
    if part == "FeedbackMessage":
        return f"unique_identifier_msgs/UUID goal_id\n{pkg}/action/{action}_Feedback feedback\n"
    sections = re.split(r"^---\s*$", text, flags=re.M)
    return sections[ACTION_PARTS[f"_{part}"]].strip("\n") + "\n"


def msg_text(type_name: str) -> str:
    pkg, name = split_type(type_name)
    part = _action_part(pkg, name)
    if part is not None:
        return part
    return _find(pkg, name, ".msg").read_text()


def field_types(text: str, pkg: str) -> list[str]:
    """Complex field types of a .msg text, as 'pkg/Type', in order of appearance."""
    out = []
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if not line or "=" in line.split()[0] if line else False:
            continue
        tokens = line.split()
        if len(tokens) < 2 or "=" in tokens[1] or (len(tokens) > 2 and tokens[2].startswith("=")):
            continue  # a constant
        base = re.sub(r"\[.*\]$", "", tokens[0])
        base = re.sub(r"<=\d+$", "", base)
        if base in PRIMITIVES or base.startswith("string<=") or base.startswith("wstring<="):
            continue
        if base == "Header":
            base = "std_msgs/Header"
        out.append(base if "/" in base else f"{pkg}/{base}")
    return out


def full_definition(type_name: str) -> str:
    """The rosbag2 schema text of ``type_name`` (e.g. 'sensor_msgs/msg/LaserScan')."""
    pkg, _ = split_type(type_name)
    top = msg_text(type_name)
    parts = [top.rstrip("\n")]
    seen: set[str] = set()

    def visit(text: str, owner_pkg: str):
        for dep in field_types(text, owner_pkg):
            if dep in seen:
                continue
            seen.add(dep)
            dep_text = msg_text(dep)
            parts.append(f"{SEPARATOR}\nMSG: {dep}\n{dep_text.rstrip(chr(10))}")
            visit(dep_text, dep.split("/")[0])

    visit(top, pkg)
    return "\n".join(parts) + "\n"


def type_hash(type_name: str) -> str:
    """RIHS01 type hash of ``type_name`` from its generated type description."""
    pkg, name = split_type(type_name)
    kind = type_name.split("/")[1] if type_name.count("/") == 2 else "msg"
    file = name.rpartition("_")[0] if kind == "action" else name
    data = json.loads(_find(pkg, file, ".json", kind).read_text())
    full = f"{pkg}/{kind}/{name}"
    for entry in data.get("type_hashes", []):
        if entry.get("type_name") == full:
            return entry["hash_string"]
    raise SchemaError(f"no type hash for {full} in its type description")
