"""The learned policy's weights file: round trip, and bad files refused with the reason."""

import numpy as np
import pytest
import yaml

from errand.policy.features import FEATURES
from errand.policy.weights import WeightsError, load_weights, save_weights


@pytest.mark.parametrize("form", ["raw", "centred"])
def test_weights_round_trip_exactly_in_either_q_form(tmp_path, form):
    from errand.policy.features import RAW_FEATURES

    w = np.random.default_rng(1).normal(size=len(FEATURES))
    n = len(RAW_FEATURES)
    w[n:] = 0.0 if form == "raw" else w[n:]
    w[:n] = w[:n] if form == "raw" else 0.0
    path = save_weights(tmp_path / "w.yaml", w, {"episodes": 12, "seed": 3})
    back, trained = load_weights(path)
    np.testing.assert_array_equal(back, w)
    assert trained == {"episodes": 12, "seed": 3, "q_form": form}
    names = yaml.safe_load(path.read_text())["features"]
    assert (names == list(RAW_FEATURES)) == (form == "raw")  # only the form's features written


def test_a_file_of_raw_and_centred_features_is_refused(tmp_path):
    p = tmp_path / "both.yaml"
    p.write_text(yaml.safe_dump({"features": ["bias", "adv_distance"], "weights": [1.0, 2.0]}))
    with pytest.raises(WeightsError, match="one Q form or the other"):
        load_weights(p)
    p.write_text(yaml.safe_dump({"features": ["adv_distance"], "weights": [1.0],
                                 "trained": {"q_form": "raw"}}))  # fmt: skip
    with pytest.raises(WeightsError, match="trained.q_form is 'raw'"):
        load_weights(p)


def test_a_file_of_fewer_features_loads_by_name_and_the_rest_weigh_nothing(tmp_path):
    """A weights file of the 14 basic features decides as it did (the rest weigh 0)."""
    from errand.policy.features import BASIC_FEATURES

    p = tmp_path / "old.yaml"
    names = list(reversed(BASIC_FEATURES))
    p.write_text(yaml.safe_dump({"features": names, "weights": list(range(1, 15))}))
    w, _ = load_weights(p)
    assert len(w) == len(FEATURES) > len(BASIC_FEATURES)
    assert w[FEATURES.index("bias")] == 14 and w[FEATURES.index("others_waiting")] == 1
    assert not w[len(BASIC_FEATURES) :].any()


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
         rf"weights of \['{FEATURES[-1]}'\] are not finite"),
        ({"features": ["bias", "nearness"], "weights": [0.0, 1.0]},
         r"features \['nearness'\] are not this build's"),
        ({"features": ["bias", "bias"], "weights": [0.0, 1.0]}, "named more than once"),
        ({"features": ["bias", "move"], "weights": [0.0]}, "1 weights, expected 2"),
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
