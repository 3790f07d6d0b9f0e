"""Configuration type checks (issue 23): booleans for numbers and numbers for
booleans, not only strings for numbers, are refused naming the key, for every
scalar key of every scenario's data file, and for vectors holding a boolean."""
import pytest

from mobman import config, scenarios

SCENARIOS = {name: scenarios._module(name).DEFAULTS for name in scenarios.names()}


def _scalar_leaves(table, prefix=""):
    for key, value in table.items():
        if isinstance(value, dict):
            if not (prefix == "" and key == config.MODES):
                yield from _scalar_leaves(value, f"{prefix}{key}.")
        elif isinstance(value, (bool, int, float)):
            yield f"{prefix}{key}", value


def _wrong_kinds(value):
    """Values of another TOML kind than `value`'s (the TOML text)."""
    if isinstance(value, bool):
        return ["1", "0.0"]  # numbers for a boolean
    return ["true", "false", '"1"']  # booleans (and a string) for a number


CASES = [(name, key, text) for name, data in SCENARIOS.items()
         for key, value in _scalar_leaves(config.defaults(data)) for text in _wrong_kinds(value)]


def _toml(key: str, text: str) -> str:
    table, _, leaf = key.rpartition(".")
    return (f"[{table}]\n" if table else "") + f"{leaf} = {text}\n"


def test_every_scenario_has_numbers_and_booleans():
    kinds = {type(v) for data in SCENARIOS.values() for _, v in _scalar_leaves(config.defaults(data))}
    assert {bool, float, int} <= kinds and len(CASES) > 100


@pytest.mark.parametrize("name, key, text", CASES, ids=[f"{c[0]}:{c[1]}={c[2]}" for c in CASES])
def test_a_value_of_the_wrong_kind_is_refused_naming_the_key(tmp_path, name, key, text):
    user = tmp_path / "user.toml"
    user.write_text(_toml(key, text))
    with pytest.raises((TypeError, ValueError), match=f"'{key}'"):
        config.load(SCENARIOS[name], user)


# Vectors are checked by the options they go into: a boolean entry too.
VECTOR_CASES = [
    pytest.param("arm-hold", None, "initial_error = [true, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]", "initial_error",
                 id="initial_error"),
    pytest.param("arm-hold", None, "[controller]\nnatural_frequency = [1.0, 1.0, 1.0, true, 1.0, 1.0, 1.0]",
                 "controller.natural_frequency", id="controller.natural_frequency"),
    pytest.param("mrac", "consistent", "[consistent.estimator]\ninitial = [true, 5.0]",
                 "consistent.estimator.initial", id="consistent.estimator.initial"),
    pytest.param("kinematics", None, "pose_q = [0.0, 0.0, false, 0.0, 0.0, 0.0, 0.0]", "pose_q",
                 id="pose_q"),
]


@pytest.mark.parametrize("name, mode, toml, key", VECTOR_CASES)
def test_a_boolean_in_a_vector_is_refused_naming_the_key(tmp_path, name, mode, toml, key):
    user = tmp_path / "user.toml"
    user.write_text(toml + "\n")
    with pytest.raises((TypeError, ValueError)) as err:
        scenarios.run(name, config=user, out=tmp_path, mode=mode)
    assert key in str(err.value), str(err.value)
