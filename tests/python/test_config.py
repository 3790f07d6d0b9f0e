"""Configuration: every refused value names the TOML key the user wrote, and no scenario replaces a key that a
mode or the user set (python/mobman/config.py)."""
import json
import re

import pytest

from mobman import config, scenarios
from mobman.toml_file import parse_toml, read_toml

# (scenario, mode, the user's TOML, the key the error must start with). Each is refused before any simulation.
WRONG_KEY_CASES = [
    ("arm-tracking", None, "[literal_3_59]\nduration = -1.0", "literal_3_59.duration"),
    ("arm-tracking", None, "[literal_3_59]\nduration = 1.0e-5", "literal_3_59.duration"),
    ("arm-tracking", None, "[literal_3_59]\norientation_rpy = [nan, 0.0, 0.0]", "literal_3_59.orientation_rpy"),
    ("arm-tracking", None, "settle_time = 30.0", "settle_time"),
    ("arm-hold", None, "duration = -1.0", "duration"),
    ("arm-hold", None, "dt = 0.0", "dt"),
    ("arm-hold", None, "settle_time = nan", "settle_time"),
    ("arm-hold", None, "settle_time = 5.0", "settle_time"),
    ("arm-hold", None, "initial_error = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]", "initial_error"),
    ("arm-hold", None, "[hold]\nposition = [nan, 0.0, 0.0]", "hold.position"),
    ("arm-hold", None, "[plant]\nfriction_smoothing_velocity = 0.0", "plant.friction_smoothing_velocity"),
    ("arm-hold", None, "[plant]\ndisturbance_frequency = -1.0", "plant.disturbance_frequency"),
    ("arm-hold", None, "[controller]\nnatural_frequency = [-1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]",
     "controller.natural_frequency"),
    ("base-tracking", None, "[model]\nmass_scale = 0.0", "model.mass_scale"),
    ("base-tracking", None, "settle_time = 200.0", "settle_time"),
    ("kinematics", None, "samples = inf", "samples"),
    ("kinematics", None, "seed = -1", "seed"),
    ("kinematics", None, "pose_q = [nan, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]", "pose_q"),
    ("mrac", "seed", "[step]\nduration = 1.0e-5", "step.duration"),
    ("mrac", "seed-payload", "[payload]\ntime = nan", "payload.time"),
    ("mrac", "seed", "[mass_estimator]\ninitial = 300.0", "mass_estimator.initial"),
    ("mrac", "consistent", "[consistent]\ndt = -1.0", "consistent.dt"),
    ("mrac", "consistent", "[consistent]\nduration = 1.0e-5", "consistent.duration"),
    ("mrac", "consistent", "[consistent.step]\nduration = 1.0e-5", "consistent.step.duration"),
    ("mrac", "consistent-payload", "[payload]\nmass = -1.0", "payload.mass"),
    ("mrac", "consistent", "[consistent.controller]\nfilter_pole = -1.0", "consistent.controller.filter_pole"),
    ("mrac", "consistent", "[consistent.controller]\nsettling_time_v = 1.0e-4", "consistent.controller.settling_time_v"),
    ("mrac", "consistent", "[consistent.estimator]\ninitial = [500.0, 5.0]", "consistent.estimator.initial"),
    ("mrac", "consistent", "[consistent.reference]\nspeed = nan", "consistent.reference.speed"),
    ("mrac", "consistent", "[consistent.line]\nspeed = nan", "consistent.line.speed"),
    ("mrac", "consistent", "[consistent.saturation_study]\nduration = -1.0", "consistent.saturation_study.duration"),
    ("mrac", "consistent-slalom", "[consistent.slalom]\ngamma = [-1.0, 1.0]", "consistent.slalom.gamma"),
    ("mrac", "consistent-slalom", "[consistent.slalom.reference]\nspeed = nan", "consistent.slalom.reference.speed"),
    ("mrac", "seed-direct", "[direct]\nmass_gamma = [-1.0, 1.0, 1.0, 1.0]", "direct.mass_gamma"),
    ("mrac", "seed-direct", "[direct]\ninertia_gamma = [1.0, 1.0]", "direct.inertia_gamma"),
    ("mrac", "seed-direct", "[direct.structured]\nmass_gamma = -1.0", "direct.structured.mass_gamma"),
    ("mrac", "seed-direct", "[direct]\nspr_pole = 100.0", "direct.spr_pole"),
    ("mrac", "seed-direct", "[controller]\nlambda = -1.0", "controller.lambda"),
    ("mrac", "seed-direct", "[controller]\nwn = nan", "controller.wn"),
    ("mrac", "seed-direct", "[mass_estimator]\nlower = 300.0", "mass_estimator.lower"),
    ("mrac", "seed-direct", "[step]\nduration = 1.0e-5", "step.duration"),
]


@pytest.mark.parametrize("name, mode, toml, key", WRONG_KEY_CASES, ids=[c[3] + "@" + c[0] for c in WRONG_KEY_CASES])
def test_the_error_names_the_key_the_user_wrote(tmp_path, name, mode, toml, key):
    user = tmp_path / "user.toml"
    user.write_text(toml + "\n")
    with pytest.raises(ValueError) as err:
        scenarios.run(name, config=user, out=tmp_path, mode=mode)
    assert str(err.value).startswith(key + ":") or str(err.value).startswith(key + "["), str(err.value)


def test_direct_parametrization_of_the_user_is_the_headline(tmp_path):
    """[direct] parametrization chose nothing before (the scenario always reported 'full')."""
    user = tmp_path / "user.toml"
    user.write_text('[direct]\nparametrization = "structured"\n')
    result = scenarios.run("mrac", config=user, out=tmp_path, mode="seed-direct")
    metrics = json.loads((tmp_path / "mrac-seed-direct" / "metrics.json").read_text())
    assert metrics["parametrization"] == "structured"
    assert metrics["m_hat_final"] == metrics["comparison"]["direct_structured"]["m_hat_final"]
    assert metrics["m_hat_final"] != metrics["comparison"]["direct_full"]["m_hat_final"]
    assert result.headline.startswith("seed-direct: structured m_hat(x)")


def test_a_key_the_scenario_replaces_is_refused(tmp_path):
    """With the slalom the adaptation gains are [consistent.slalom]'s: a gamma given for the estimator is refused."""
    user = tmp_path / "user.toml"
    user.write_text("[consistent.estimator]\ngamma = [5.0, 5.0]\n")
    with pytest.raises(ValueError, match=r"^consistent\.estimator\.gamma: not used with variant\.slalom = true"):
        scenarios.run("mrac", config=user, out=tmp_path, mode="consistent-slalom")


def test_load_records_the_keys_given():
    cfg = config.load("mrac.toml", None, "consistent-slalom")
    assert cfg.given == {"variant.design", "variant.slalom"}
    assert config.load("mrac.toml").given == frozenset()


def test_non_utf8_toml_names_the_file_and_offset(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_bytes(b"a = 1\nb = '\xff'\n")
    with pytest.raises(ValueError, match=re.escape(f"config: {path} is not UTF-8 text: byte 0xff at offset 11")):
        read_toml(path)
    with pytest.raises(ValueError, match="x is not valid TOML"):
        parse_toml(b"a = [", "x")


def test_declared_key_reads_through_the_options_domain():
    samples = config.integer(config.Domain.between(10, 100))
    assert samples.read(20, "samples") == 20
    for bad, message in [(5, r"samples: must be an integer in \[10, 100\], got 5"), (2.0, "expected an integer"),
                         (True, "expected an integer"), (float("inf"), "expected an integer")]:
        with pytest.raises(ValueError, match=message):
            samples.read(bad, "samples")
    pose = config.vector(3)
    assert pose.read([1, 2, 3], "p").tolist() == [1.0, 2.0, 3.0]
    with pytest.raises(ValueError, match=r"^p: entry 1 must be finite, got nan"):
        pose.read([1.0, float("nan"), 3.0], "p")
    with pytest.raises(ValueError, match=r"^p: needs 3 entries, got 2"):
        pose.read([1.0, 2.0], "p")


def test_base_tracking_reference_errors_name_the_table(tmp_path):
    user = tmp_path / "user.toml"
    user.write_text('reference = "line"\n[references.line]\nspeed = nan\n')
    with pytest.raises(ValueError, match=r"^references\.line\.speed: must be > 0"):
        scenarios.run("base-tracking", config=user, out=tmp_path)
