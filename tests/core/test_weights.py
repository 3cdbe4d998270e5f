"""The learned policy's weights file: round trip, and bad files refused with the reason."""

import numpy as np
import pytest
import yaml

from errand.policy.features import FEATURES
from errand.policy.weights import WeightsError, load_weights, save_weights


def test_weights_round_trip_exactly(tmp_path):
    w = np.random.default_rng(1).normal(size=len(FEATURES))
    path = save_weights(tmp_path / "w.yaml", w, {"episodes": 12, "seed": 3})
    back, trained = load_weights(path)
    np.testing.assert_array_equal(back, w)
    assert trained == {"episodes": 12, "seed": 3}


def write(tmp_path, data):
    p = tmp_path / "bad.yaml"
    p.write_text(yaml.safe_dump(data) if not isinstance(data, str) else data)
    return p


@pytest.mark.parametrize(
    "data,reason",
    [
        ({"features": list(FEATURES), "weights": [0.0] * 3}, "3 weights, expected"),
        ({"features": list(FEATURES), "weights": [0.0] * (len(FEATURES) - 1) + [".nan"]},
         "must be numbers|not finite"),
        ({"features": list(FEATURES), "weights": [0.0] * (len(FEATURES) - 1) + [float("nan")]},
         r"weights of \['others_waiting'\] are not finite"),
        ({"features": ["bias"], "weights": [0.0]}, "are not this build's"),
        ({"weights": [0.0]}, "expected a mapping with 'features' and 'weights'"),
        ("weights: [1, 2", "not YAML"),
    ],
)  # fmt: skip
def test_a_bad_weights_file_is_refused_with_the_reason(tmp_path, data, reason):
    with pytest.raises(WeightsError, match=reason):
        load_weights(write(tmp_path, data))


def test_a_missing_weights_file_is_refused(tmp_path):
    with pytest.raises(WeightsError, match="no such weights file"):
        load_weights(tmp_path / "nothing.yaml")
