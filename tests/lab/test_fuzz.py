"""Every loader, fed mutated files and arbitrary requests (hypothesis, a bounded example count;
``python bench/fuzz.py`` runs the same targets longer): each input loads or is refused with the
loader's own error naming the file and the key path, never an unhandled exception; numbers out
of every real office's range (a wall at 1e308 m, a covariance of 1e308 or NaN) are refused."""

import pytest
from errand_lab.fuzz import OFFICES, TARGETS, finite_and_bounded
from hypothesis import HealthCheck, given, settings

from office_sim.office import load_office

#: Examples per target in the suite (bench/fuzz.py runs thousands); the MDP files are 150 and
#: 225 kB of YAML, so each of its examples costs a tenth of a second.
EXAMPLES = {"office": 150, "scenario": 150, "mdp": 30, "task_requests": 150, "bag": 150}


@pytest.mark.parametrize("name", list(TARGETS))
def test_every_input_loads_or_is_refused_naming_the_file_and_key(name):
    strategy, check = TARGETS[name]
    seen = []

    slow = [HealthCheck.too_slow, HealthCheck.data_too_large]

    @settings(max_examples=EXAMPLES[name], deadline=None, derandomize=True, database=None,
              suppress_health_check=slow)  # fmt: skip
    @given(strategy)
    def run(case):
        seen.append(check(case))

    run()
    assert set(seen) <= {"loaded", "refused"} and "refused" in seen


@pytest.mark.parametrize("office", OFFICES, ids=lambda p: p.stem)
def test_the_shipped_offices_are_within_the_bounds(office):
    assert finite_and_bounded(load_office(office)) == []


def test_a_file_that_cannot_be_read_as_text_is_refused_naming_it(tmp_path):
    from errand.mdp import MDPError, load_mdp
    from office_sim.office import OfficeError

    binary = tmp_path / "binary.yaml"
    binary.write_bytes(b"name: \xff\xfe\x00 bad")
    for path in (tmp_path, binary):  # a directory, bytes that are not UTF-8
        with pytest.raises(OfficeError, match=f"{path}: <file>: cannot be read"):
            load_office(path)
        with pytest.raises(MDPError, match=str(path)):
            load_mdp(path)
