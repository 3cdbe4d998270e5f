"""Formatting the figures of a result file: numbers, intervals, shares, tables."""

from __future__ import annotations


# ---------------------------------------------------------------- formatting
def num(x, d: int = 1) -> str:
    """``x`` with ``d`` decimals; ``-`` for a missing value."""
    return "-" if x is None else f"{x:.{d}f}"


def ci(st: dict | None, d: int = 0, unit: str = "") -> str:
    """``mean [lo, hi]`` of a summary statistic (the JSON's ``mean`` and ``ci95``)."""
    if not st or st.get("mean") is None:
        return "-"
    lo, hi = (st.get("ci95") or [None, None])[:2]
    m = f"{st['mean']:.{d}f}{unit}"
    return m if lo is None or hi is None else f"{m} [{lo:.{d}f}, {hi:.{d}f}]"


def pm(st: dict | None, d: int = 3) -> str:
    """``mean ± se`` of a summary statistic that has no interval."""
    if not st or st.get("mean") is None:
        return "-"
    se = st.get("se")
    return f"{st['mean']:.{d}f}" if se is None else f"{st['mean']:.{d}f} ± {se:.{d}f}"


def pct(x, lohi=None, d: int = 0) -> str:
    """A fraction as a percentage, with its interval when given."""
    if x is None:
        return "-"
    out = f"{100 * x:.{d}f} %"
    if lohi and lohi[0] is not None and lohi[1] is not None:
        out += f" [{100 * lohi[0]:.{d}f}, {100 * lohi[1]:.{d}f}]"
    return out


def met(ok) -> str:
    return "-" if ok is None else ("met" if ok else "not met")


def yes(b) -> str:
    return "-" if b is None else ("yes" if b else "no")


def table(head: list[str] | str, rows: list[list]) -> str:
    """A markdown table; ``head`` its column titles, or one string of them joined by " | "."""
    if isinstance(head, str):
        head = head.split(" | ")

    def cell(c) -> str:
        return str(c).replace("|", "\\|")

    lines = ["| " + " | ".join(map(cell, head)) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(map(cell, r)) + " |" for r in rows]
    return "\n".join(lines)


def by_number(d: dict) -> list[str]:
    """The keys of ``d`` in numeric order where they are numbers, else in the file's order."""
    keys = list(d)
    try:
        return sorted(keys, key=float)
    except (TypeError, ValueError):
        return keys


def para(*parts: str) -> str:
    return " ".join(p for p in parts if p)


def repo_path(p: str | None) -> str:
    """A path the JSON recorded, relative to the repository where it names one of its folders."""
    if not p:
        return "-"
    for folder in ("config/", "runs/", "bench/"):
        i = p.find("/" + folder)
        if p.startswith("/") and i >= 0:
            return p[i + 1 :]
    return p
