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
    # Angles and positions beyond their declared domains (finite but meaningless: 1e300 rad, 30 rad of roll).
    ("kinematics", None, "pose_q = [1.0e300, 0.6, -0.4, 1.2, 0.5, -0.8, 0.2]", "pose_q"),
    ("kinematics", None, "pose_q = [0.3, 0.6, -0.4, 1.2, 0.5, -0.8, 7.0]", "pose_q"),
    ("arm-hold", None, "initial_error = [1.0e300, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05]", "initial_error"),
    ("arm-hold", None, "[hold]\nposition = [-1.0e300, -0.1, 0.25]", "hold.position"),
    ("arm-hold", None, "[hold]\norientation_rpy = [1.0e300, 0.0, 0.0]", "hold.orientation_rpy"),
    ("arm-hold", None, "[hold]\ninitial_guess = [1.0e300, 0.5, 0.0, 1.2, 0.0, 1.2, 0.0]", "hold.initial_guess"),
    ("arm-tracking", None, "initial_error = [0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 1.0e300]", "initial_error"),
    ("arm-tracking", None, "[trajectory]\ninitial_guess = [1.0e300, 0.5, 0.0, 1.2, 0.0, 1.2, 0.0]",
     "trajectory.initial_guess"),
    ("arm-tracking", None, "[trajectory]\norientation_rpy = [0.0, 30.0, 0.0]", "trajectory.orientation_rpy"),
    ("whole-body", "corner", "[task.corner]\norientation_rpy = [0.0, 30.0, 0.0]", "task.corner.orientation_rpy"),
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


@pytest.mark.parametrize("mode, toml, message", [
    ("seed", "[consistent]\ndt = nan", "consistent.dt: not used with variant.design = 'seed'"),
    ("consistent", "[mass_estimator]\ninitial = 160.0", "mass_estimator.initial: not used with variant.design = "
                                                      "'consistent'"),
    ("seed-direct", "[consistent.step]\nsize = 0.2", "consistent.step.size: not used with variant.design = 'direct'"),
    ("seed", "[payload]\nmass = 200.0", "payload.mass: not used with variant.design = 'seed' and variant.payload = "
                                        "false"),
    ("consistent", "[consistent.slalom.reference]\namplitude = nan",
     "consistent.slalom.reference.amplitude: not used with variant.slalom = false"),
    ("consistent-slalom", "[consistent.line]\nspeed = 0.3", "consistent.line.speed: not used with variant.slalom = true"),
])
def test_a_key_of_a_table_the_variant_does_not_read_is_refused(tmp_path, mode, toml, message):
    """A value set for another design was ignored (the run did not read its table): now refused, by name."""
    user = tmp_path / "user.toml"
    user.write_text(toml + "\n")
    with pytest.raises(ValueError, match="^" + re.escape(message)):
        scenarios.run("mrac", config=user, out=tmp_path, mode=mode)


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


def test_a_reference_table_not_chosen_is_checked_too(tmp_path):
    """[references.circle] radius = nan was ignored when reference = 'sine' (the run used another table)."""
    user = tmp_path / "user.toml"
    user.write_text('[references.circle]\nradius = nan\n')
    with pytest.raises(ValueError, match=r"^references\.circle\.radius: must be > 0, got nan"):
        scenarios.run("base-tracking", config=user, out=tmp_path)


def test_base_tracking_reference_errors_name_the_table(tmp_path):
    user = tmp_path / "user.toml"
    user.write_text('reference = "line"\n[references.line]\nspeed = nan\n')
    with pytest.raises(ValueError, match=r"^references\.line\.speed: must be > 0"):
        scenarios.run("base-tracking", config=user, out=tmp_path)


def _api_cases():
    """(label, call, the key the error must start with): functions whose errors named another table's key."""
    from mobman import _core
    arm = __import__("mobman").Arm.lwa3()
    path = _core.references.ArmPathOptions(
        centre=[0.42, -0.1, 0.25], velocity=[0, 0, 0], amplitude=[0.0, 0.05, 0.0], phase=[0, 0, 0],
        angular_frequency=1.0, orientation_rpy=[0.0, 3.14159, 0.0], initial_guess=[0.0, 0.5, 0.0, 1.2, 0.0, 1.2, 0.0],
        ik_weights=[1.0] * 7)
    line = {"type": "line", "start": [0.0, 0.0], "heading": 0.0, "speed": 0.5}
    traj = _core.references.BaseTrajectory.from_dict
    m = config.load("mrac.toml")
    from mobman.scenarios import mrac
    plant, controller = mrac.planar_plant(m, False), mrac.planar_controller(m, m["controller"])
    step = _core.experiments.StepOptions(size=0.5, duration=0.01)
    return [
        ("line speed", lambda: traj(dict(line, speed=0.0), 0.0, "references.fast"), "references.fast.speed"),
        ("circle radius", lambda: traj({"type": "circle", "centre": [0, 0], "radius": -1.0, "speed": 1.0,
                                        "phase": 0.0, "ccw": True}, 0.0, "loop"), "loop.radius"),
        ("sine wavenumber", lambda: traj({"type": "sine", "start": [0, 0], "speed": 0.1, "amplitude": 1.0,
                                          "wavenumber": float("nan")}, 0.0, "s"), "s.wavenumber"),
        ("eight period", lambda: traj({"type": "figure_eight", "centre": [0, 0], "amplitude": 1.0, "period": 0.0},
                                      0.0, "r8"), "r8.period"),
        ("waypoint times", lambda: traj({"type": "waypoints", "t": [0.0, 1.0, 1.0], "points": [[0, 0], [1, 0], [2, 0]],
                                         "start_velocity": [1, 0], "end_velocity": [1, 0], "min_speed": 0.01}, 0.0,
                                        "w"), "w.t[2]"),
        ("waypoint min_speed", lambda: traj({"type": "waypoints", "t": [0.0, 1.0], "points": [[0, 0], [1, 0]],
                                             "start_velocity": [1, 0], "end_velocity": [1, 0], "min_speed": -1.0},
                                            0.0, "w"), "w.min_speed"),
        ("line unknown key", lambda: traj(dict(line, radius=1.0), 0.0, "l"), "l.radius"),
        ("line bool speed", lambda: traj(dict(line, speed=True), 0.0, "l"), "l.speed"),
        ("feasibility duration", lambda: _core.experiments.arm_path_feasibility(arm, path, -1.0, 0.01), "duration"),
        ("feasibility dt", lambda: _core.experiments.arm_path_feasibility(arm, path, 1.0, 0.0), "dt"),
        ("reference t0", lambda: _core.references.JointReference(arm, path, float("nan"), 0.01, 5), "t0"),
        ("reference dt", lambda: _core.references.JointReference(arm, path, 0.0, -0.01, 5), "dt"),
        ("reference steps", lambda: _core.references.JointReference(arm, path, 0.0, 0.01, 0), "steps"),
        ("loop duration", lambda: _core.sim.LoopSettings.for_duration(-1.0, 1e-3), "duration"),
        ("planar step dt", lambda: _core.experiments.planar_step_response(plant, controller, 150.0, 4.25, step, 0.0),
         "dt"),
    ]


@pytest.mark.parametrize("case", range(15))
def test_api_errors_name_the_argument_or_the_table_given(case):
    label, call, key = _api_cases()[case]
    with pytest.raises(ValueError) as err:
        call()
    assert str(err.value).startswith(key + ":"), f"{label}: {err.value}"


def test_a_bad_vehicle_file_is_named_with_its_key(tmp_path):
    vehicle = tmp_path / "vehicle.toml"
    text = (config.DATA / "rmp400.toml").read_text()
    vehicle.write_text(text.replace("mu_lateral = 0.5", "mu_lateral = 0.01"))  # below mu_longitudinal
    user = tmp_path / "user.toml"
    user.write_text(f"vehicle = {str(vehicle)!r}\n")
    with pytest.raises(ValueError) as err:
        scenarios.run("base-tracking", config=user, out=tmp_path)
    assert str(err.value).startswith(f"{vehicle}: friction.mu_longitudinal: must be < mu_lateral"), str(err.value)


@pytest.mark.parametrize("name, toml, key", [
    ("kinematics", "pose_q = [true, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]", "pose_q"),
    ("arm-hold", "[controller]\nnatural_frequency = [true, 20.0, 20.0, 20.0, 20.0, 20.0, 20.0]",
     "controller.natural_frequency"),
    ("arm-hold", "initial_error = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 'x']", "initial_error"),
])
def test_a_list_of_numbers_takes_numbers_only(tmp_path, name, toml, key):
    """NumPy reads [true, 20.0] as [1.0, 20.0]: a bool among numbers ran as 1 (a string gave a TypeError naming
    the key without its table)."""
    user = tmp_path / "user.toml"
    user.write_text(toml + "\n")
    with pytest.raises(ValueError, match=rf"^config: '{re.escape(key)}' must be a list of float, got \["):
        scenarios.run(name, config=user, out=tmp_path)


def test_options_refuse_numbers_beyond_their_type_under_the_key():
    """A Python int beyond float64 (or beyond an integer option) gave a RuntimeError of pybind11; a bool among a
    vector's numbers was read as 1."""
    from mobman import _core
    with pytest.raises(ValueError, match=r"^size: 1\d+ does not fit in a float64 number"):
        _core.experiments.StepOptions(size=2**2000, duration=1.0)
    with pytest.raises(ValueError, match=r"^substeps: 1180591620717411303424 is out of the range of an integer"):
        _core.sim.SimulationOptions(duration=1.0, dt=1e-3, substeps=2**70)
    with pytest.raises(ValueError, match=r"^samples: -\d+ is out of the range of an integer"):
        config.integer(config.Domain.between(10, 100)).read(-2**70, "samples")
    with pytest.raises(ValueError, match=r"^p: expected a list of numbers, got \[True, 0.0, 0.0\]"):
        config.vector(3).read([True, 0.0, 0.0], "p")
    with pytest.raises(ValueError, match=r"^p: cannot convert to float64"):
        config.vector(3).read([2**2000, 0.0, 0.0], "p")


def test_renamed_keeps_the_type_of_a_type_error():
    with pytest.raises(TypeError, match=r"^controller\.gain: expected real numbers"):
        with config.renamed({"gain": "controller.gain"}):
            raise TypeError("gain: expected real numbers")


# ---- the loader's parts on small tables with known answers (make mutate's mutmut part runs these) ----------
def test_inherited_tables_are_filled_recursively_and_what_the_file_sets_wins():
    own = {"a": {"x": 1, "deep": {"p": 1}}, "c": 4}
    inherited = {"a": {"x": 0, "y": 2, "deep": {"p": 0, "q": 5}}, "b": 3}
    assert config._filled(own, inherited) == {"a": {"x": 1, "y": 2, "deep": {"p": 1, "q": 5}}, "b": 3, "c": 4}
    assert config._filled(5, {"a": 1}) == 5 and config._filled({"a": 1}, 5) == {"a": 1}
    # a data file that sets part of an inherited table: mobile_manipulation.toml's controller.base
    mm, mrac = config.defaults("mobile_manipulation.toml"), config.defaults("mrac.toml")
    base = mm["controller"]["base"]
    assert {k: base[k] for k in mrac["consistent"]["controller"]} == mrac["consistent"]["controller"]
    assert base["estimator"]["gamma"] == [20.0, 50.0]  # its own


def test_a_mode_that_does_not_exist_is_refused_with_the_modes_there_are():
    modes = config.modes("mrac.toml")
    assert modes[:2] == ["seed", "seed-exact"] and len(modes) == len(set(modes)) > 5  # file order
    with pytest.raises(ValueError, match=re.escape(f"mrac.toml: --mode must be one of {modes}, got 'nope'")):
        config.load("mrac.toml", mode="nope")
    with pytest.raises(ValueError, match=re.escape("arm_hold.toml: has no modes, got --mode 'x'")):
        config.load("arm_hold.toml", mode="x")
    assert config.modes("arm_hold.toml") == []


def test_merge_applies_tables_and_names_the_wrong_key():
    base = {"a": {"b": 1.0, "v": [1.0]}, "s": "x"}
    config.merge(base, {"a": {"b": 2.0, "v": [3.0, 4.0]}})
    assert base == {"a": {"b": 2.0, "v": [3.0, 4.0]}, "s": "x"}
    with pytest.raises(ValueError, match=re.escape("config: unknown key 'zz'; allowed: ['a', 's']")):
        config.merge(base, {"zz": 1})
    with pytest.raises(ValueError, match=re.escape("config: unknown key 'p.a.zz'; allowed: ['b', 'v']")):
        config.merge(base, {"a": {"zz": 1}}, "p.")
    with pytest.raises(ValueError, match=re.escape("config: 'a' must be a table")):
        config.merge(base, {"a": 1.0})
    with pytest.raises(ValueError, match=re.escape("config: 'v' must be a list of float, got ['x']")):
        config.merge({"v": [1.0]}, {"v": ["x"]})  # the kind of the default's entries


def test_every_source_of_a_key_is_given_and_applied_in_order(tmp_path):
    user = tmp_path / "user.toml"
    user.write_text("[consistent]\nduration = 7.0\n")
    cfg = config.load("mrac.toml", user, "consistent-slalom", {"consistent": {"dt": 0.002}, "plant": {"mass": 160.0}})
    assert cfg.given == {"variant.design", "variant.slalom", "consistent.duration", "consistent.dt", "plant.mass"}
    assert (cfg["consistent"]["duration"], cfg["consistent"]["dt"], cfg["plant"]["mass"]) == (7.0, 0.002, 160.0)
    mode = config.defaults("mrac.toml")["modes"]["consistent-slalom"]["variant"]
    assert {k: cfg["variant"][k] for k in mode} == mode
    with pytest.raises(ValueError, match=re.escape("config: unknown key 'modes.consistent-slalom.zz'")):
        config.merge(config.defaults("mrac.toml"), {"zz": 1}, "modes.consistent-slalom.")
    with pytest.raises(ValueError, match=re.escape("config: unknown key 'zz'")):
        config.load("mrac.toml", overrides={"zz": 1})
    config.refuse_override({"plant": {}}, "plant.mass", "here")  # a plain table: nothing given, nothing refused
    with pytest.raises(ValueError, match=re.escape("plant.mass: not used by the test; remove it")):
        config.refuse_override(cfg, "plant.mass", "by the test")
