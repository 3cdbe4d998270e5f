"""What a recording holds, read back from the ``.rrd`` by the rerun CLI that ships with rerun-sdk
(``rerun rrd print``): per entity path, its chunks, its rows (one per logged message) and the
chunks' size. The bench of the recording's size and the logger's tests count with it."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

_CHUNK = re.compile(r"^Chunk\(\S+\) with (\d+) rows \(([\d.]+) (B|KiB|MiB|GiB)\) - (\S+)")
_UNIT = {"B": 1, "KiB": 1 << 10, "MiB": 1 << 20, "GiB": 1 << 30}


def rerun_cli() -> Path:
    """The rerun executable beside this interpreter (the venv's, from rerun-sdk)."""
    return Path(sys.executable).with_name("rerun")


def rrd_entity_stats(path) -> dict[str, tuple[int, int, int]]:
    """{entity path: (chunks, rows, bytes)} of the recording at ``path``; RuntimeError with the
    CLI's message when the file cannot be read."""
    out = subprocess.run(
        [str(rerun_cli()), "rrd", "print", str(path)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    if out.returncode != 0:
        raise RuntimeError(f"rerun rrd print {path}: {out.stderr.strip()[-500:]}")
    stats: dict[str, list[int]] = {}
    for line in out.stdout.splitlines():
        m = _CHUNK.match(line)
        if m is None:
            continue
        rows, size, unit, entity = int(m[1]), float(m[2]), m[3], m[4]
        s = stats.setdefault(entity, [0, 0, 0])
        s[0] += 1
        s[1] += rows
        s[2] += int(size * _UNIT[unit])
    return {k: (c, r, b) for k, (c, r, b) in stats.items()}
