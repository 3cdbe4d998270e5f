"""The learned policy's weights file (``config/policy/*.yaml``): the feature names, in order, the
weights, and what trained them.

    features: [bias, move, ...]
    weights: [0.12, -3.4, ...]
    trained: {episodes: 4000, seed: 0, ...}

Loading checks everything and says what is wrong: a missing file, a feature this build does not
compute (or one named twice), a weight count that does not match the names, a weight that is not a
finite number. A file may name a subset of this build's features, in any order (a file of the
14 BASIC_FEATURES, say): each weight goes to its feature by name, and the features the file
leaves out weigh 0.

A file names raw features (the ``raw`` Q form) or ``mean_*`` and
``adv_*`` ones (the ``centred`` form), never both; loading puts the form in ``trained["q_form"]``.
Saving writes the features of the weights' form.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from .features import ADV_FEATURES, BASIC_FEATURES, FEATURES, MEAN_FEATURES, RAW_FEATURES


class WeightsError(ValueError):
    pass


def full_weights(w) -> np.ndarray:
    """A weight vector of this build's FEATURES from one of FEATURES, of the 14 BASIC_FEATURES
    or of the RAW_FEATURES (a checkpoint or curve of fewer features: those it lacks weigh
    0)."""
    w = np.asarray(w, dtype=float)
    if w.shape in ((len(BASIC_FEATURES),), (len(RAW_FEATURES),)):
        w = np.concatenate([w, np.zeros(len(FEATURES) - len(w))])
    return w


def q_form_of(weights) -> str:
    """``centred`` when any mean_* or adv_* weight is non-zero, else ``raw``."""
    return "centred" if np.any(np.asarray(weights, dtype=float)[len(RAW_FEATURES) :]) else "raw"


def form_features(q_form: str) -> tuple[str, ...]:
    return RAW_FEATURES if q_form == "raw" else MEAN_FEATURES + ADV_FEATURES


def save_weights(path: str | Path, weights, trained: dict | None = None) -> Path:
    """Writes the features of ``trained["q_form"]`` (if given; else the weights' own form)."""
    w = np.asarray(weights, dtype=float)
    if w.shape != (len(FEATURES),) or not np.all(np.isfinite(w)):
        raise WeightsError(f"{path}: weights must be {len(FEATURES)} finite numbers")
    form = (trained or {}).get("q_form") or q_form_of(w)
    names = form_features(form)
    idx = [FEATURES.index(x) for x in names]
    if np.any(np.delete(w, idx)):
        raise WeightsError(f"{path}: weights outside the {form} form's features are not 0")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    data = {"features": list(names), "weights": [float(x) for x in w[idx]],
            "trained": trained or {}}  # fmt: skip
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(yaml.safe_dump(data, sort_keys=False))
    tmp.replace(path)
    return path


def load_weights(path: str | Path) -> tuple[np.ndarray, dict]:
    """(weights, trained) from ``path``; raises :class:`WeightsError` with the reason."""
    path = Path(path)
    if not path.is_file():
        raise WeightsError(f"{path}: no such weights file")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise WeightsError(f"{path}: not YAML ({exc})") from None
    if not isinstance(data, dict) or "weights" not in data or "features" not in data:
        raise WeightsError(f"{path}: expected a mapping with 'features' and 'weights'")
    names = data["features"]
    if not isinstance(names, list) or not all(isinstance(x, str) for x in names):
        raise WeightsError(f"{path}: 'features' must be a list of feature names")
    unknown = [x for x in names if x not in FEATURES]
    if unknown:
        raise WeightsError(
            f"{path}: features {unknown} are not this build's (it computes {list(FEATURES)})"
        )
    twice = sorted({x for x in names if names.count(x) > 1})
    if twice:
        raise WeightsError(f"{path}: features {twice} are named more than once")
    raw = data["weights"]
    if not isinstance(raw, list) or len(raw) != len(names):
        n = len(raw) if isinstance(raw, list) else "no list of"
        raise WeightsError(f"{path}: {n} weights, expected {len(names)} (one per feature named)")
    try:
        given = np.array([float(x) for x in raw])
    except (TypeError, ValueError):
        raise WeightsError(f"{path}: weights must be numbers, got {raw}") from None
    bad = [names[i] for i in np.flatnonzero(~np.isfinite(given))]
    if bad:
        raise WeightsError(f"{path}: weights of {bad} are not finite")
    raw = [x for x in names if x in RAW_FEATURES]
    centred = [x for x in names if x not in RAW_FEATURES]
    if raw and centred:
        raise WeightsError(f"{path}: names raw features ({raw[0]}, ...) and centred ones "
                           f"({centred[0]}, ...); a file is one Q form or the other")  # fmt: skip
    form = "centred" if centred else "raw"
    trained = dict(data.get("trained") or {})
    if trained.get("q_form", form) != form:
        raise WeightsError(f"{path}: trained.q_form is {trained['q_form']!r} but its features "
                           f"are the {form} form's")  # fmt: skip
    trained["q_form"] = form
    w = np.zeros(len(FEATURES))
    w[[FEATURES.index(x) for x in names]] = given
    return w, trained
