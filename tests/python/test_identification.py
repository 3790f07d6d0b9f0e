"""mobman run identification --mode arm and mobman.identification.arm (docs/identification.md): base parameters
reproduce the torques, the estimates recover the simulated truth (held-out torque < 5 % per joint, identifiable
parameters and friction within stated errors), the consistent estimate is physically consistent, bad input is
refused (limits, non-finite samples, unexcited directions), the identified model is written, reloads and tracks."""
import json
import tomllib

import numpy as np
import pytest

from mobman import _core, config, scenarios
from mobman.arm import DATA, Arm
from mobman.identification import arm as ida
from mobman.scenarios import identification

SETTINGS = config.defaults("identification.toml")["arm"]


@pytest.fixture(scope="module")
def prior():
    return Arm.lwa3().with_friction_smoothing(SETTINGS["run"]["friction_smoothing_velocity"])


@pytest.fixture(scope="module")
def basis(prior):
    return ida.base_parameters(prior, **SETTINGS["base_parameters"], seed=0)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("identification")
    result = scenarios.run("identification", out=out, mode="arm")
    directory = out / "identification-arm"
    return result, json.loads((directory / "metrics.json").read_text()), directory


def _consistent_links(mass, com, inertia) -> bool:
    """The test's own check: m > 0, the inertia about the CoM positive definite, triangle inequalities."""
    d = np.linalg.eigvalsh(np.asarray(inertia))
    return bool(mass > 0 and d[0] > 0 and d[2] <= d[0] + d[1] + 1e-15)


# ---- base parameters ---------------------------------------------------------------------------------------
def test_base_parameters_reproduce_the_torques_of_any_parameter_vector(prior, basis):
    q, qd, qdd = ida.random_states(prior, 100, seed=99)  # states the QR never saw
    Y = prior.regressor(q, qd, qdd, smooth=True)
    rng = np.random.default_rng(5)
    for pi in (prior.dynamic_parameters(), rng.normal(size=Y.shape[-1])):  # Y pi = Y_b K pi for every pi
        tau = Y @ pi
        np.testing.assert_allclose(basis.regressor(Y) @ basis.of(pi), tau, rtol=0, atol=1e-10 * max(1, np.abs(tau).max()))


def test_base_parameter_count_is_the_rank_and_the_unused_columns_are_zero(prior, basis):
    W = prior.regressor(*ida.random_states(prior, 150, seed=3), smooth=True).reshape(-1, 91)
    assert basis.count == np.linalg.matrix_rank(W) == 64  # 43 inertial (as the Panda's, Gaz et al. 2019) + 21 friction
    assert basis.diagonal[basis.count - 1] > 1e4 * basis.tolerance > 1e8 * basis.diagonal[basis.count]
    # Link 1 turns about the vertical: of its parameters only Izz reaches a joint torque.
    unused = basis.groupings()[-1]
    norms = np.linalg.norm(W, axis=0)
    zero = [basis.names[j] for j in np.flatnonzero(norms <= 1e-12 * norms.max())]  # rounding: link_3.m ~1e-16
    assert sorted(unused.split(": ")[1].split(", ")) == sorted(zero)
    assert {f"link_1.{p}" for p in ida.INERTIAL_NAMES if p != "Izz"} <= set(zero)
    assert any(g.startswith("link_1.Izz") or "link_1.Izz" in g for g in basis.groupings()[:-1])


# ---- estimators on synthetic data (the truth known exactly) ----------------------------------------------
def test_least_squares_recover_the_truth_within_their_confidence_intervals(prior, basis):
    Y_b = basis.regressor(prior.regressor(*ida.random_states(prior, 400, seed=11), smooth=True))
    truth = basis.of(prior.dynamic_parameters())
    std = np.array([0.5, 0.5, 0.2, 0.2, 0.05, 0.05, 0.01])  # per joint
    tau = Y_b @ truth + np.random.default_rng(2).normal(size=(400, 7)) * std
    ols, wls = ida.weighted_least_squares(Y_b, tau, confidence=0.95)
    np.testing.assert_allclose(wls.residual_std, std, rtol=0.15)  # the WLS weights are the joints' noise
    for est in (ols, wls):
        inside = np.abs(est.base - truth) <= est.half_width
        assert inside.mean() >= 0.85, (est.method, inside.mean())  # 95 % intervals
    assert np.median(wls.half_width / ols.half_width) < 1.0  # weighting the noisy joints down pays


def test_consistent_estimate_is_physically_consistent_and_fits_noise_free_data(prior, basis):
    truth = prior.scaled(_core.ModelScaling(mass_scale=1.1, inertia_scale=1.3, friction_scale=1.2))
    q, qd, qdd = ida.random_states(prior, 300, seed=4)
    Y = prior.regressor(q, qd, qdd, smooth=True)
    tau = Y @ truth.dynamic_parameters()
    est = ida.consistent_estimate(prior, basis, Y, tau, np.ones(7), prior_weight=1e-8, confidence=0.95,
                                   max_evaluations=300)
    mass, com, inertia = ida.link_inertials(est.parameters, 7)
    assert all(_consistent_links(m, c, i) for m, c, i in zip(mass, com, inertia))
    np.testing.assert_allclose(Y @ est.parameters, tau, rtol=0, atol=1e-3)
    assert np.all(est.parameters[70:] >= 0)


def test_log_cholesky_round_trip(prior):
    links = prior.dynamic_parameters()[:70].reshape(7, 10)
    np.testing.assert_allclose(ida._theta_to_link(ida._link_to_theta(links)), links, rtol=1e-12, atol=1e-14)
    theta = np.random.default_rng(8).normal(size=(50, 10))  # any theta is a consistent link
    pi = ida._theta_to_link(theta)
    m, _, inertia = ida.link_inertials(pi.ravel(), 50)
    assert all(_consistent_links(a, None, b) for a, b in zip(m, inertia))


# ---- refusals ---------------------------------------------------------------------------------------------
def _options():
    return ida.ExcitationOptions(**{**SETTINGS["excitation"], "home": tuple(SETTINGS["excitation"]["home"])})


def test_a_trajectory_beyond_the_limits_is_refused_before_it_is_run(prior):
    workspace = ida.Workspace(**SETTINGS["workspace"])
    traj = ida.random_trajectory(prior, _options(), workspace, seed=3)
    a, b = traj.a.copy(), traj.b.copy()
    a[2, 0] = 1.0  # joint 3: a fundamental of 1 rad/s amplitude (its position, +-1.6 rad, stays inside)
    fast = ida.FourierTrajectory(traj.period, traj.offset, a, b)
    with pytest.raises(ValueError, match=r"trajectory: joint_3 velocity -?[\d.]+ rad/s exceeds its limit 0.4189 rad/s"):
        ida.measure(prior, prior, fast, workspace, dict(SETTINGS["run"], periods=50), ida.sensors_of(
            prior, SETTINGS["sensors"], 0))  # 50 periods would take a minute: refused at once
    for q0, what in (([0.0, 1.9, 0.0, 0.0, 0.0, 0.0, 0.0], "height"),  # leaning forward, stretched: below the deck
                     ([0.0] * 7, "distance from the base axis")):     # upright: above the first module
        still = ida.FourierTrajectory(traj.period, np.array(q0), traj.a * 0, traj.b * 0)
        with pytest.raises(ValueError, match=f"trajectory: flange {what} .* is not above the workspace's"):
            ida.check_trajectory(prior, still, workspace, 0.01)


def test_a_non_finite_measurement_is_refused_naming_the_sample(prior):
    sensors = ida.sensors_of(prior, SETTINGS["sensors"], 0)
    t = np.arange(2000) * 1e-3
    recorded = {"t": t, "q": np.zeros((2000, 7)), "tau": np.zeros((2000, 7))}
    recorded["tau"][1234, 2] = np.nan
    with pytest.raises(ValueError, match="tau of sample 1234 is not finite"):
        ida.process(recorded, sensors, 1.0)


def test_a_trajectory_that_does_not_move_a_joint_is_reported_with_its_unidentifiable_directions(prior, basis):
    traj = ida.random_trajectory(prior, _options(), ida.Workspace(**SETTINGS["workspace"]), seed=3)
    a, b = traj.a.copy(), traj.b.copy()
    a[6], b[6] = 0.0, 0.0  # joint 7 held
    still = ida.FourierTrajectory(traj.period, traj.offset, a, b)
    t = np.linspace(0, traj.period, 500, endpoint=False)
    Y_b = basis.regressor(prior.regressor(*still.sample(t), smooth=True))
    with pytest.raises(ida.RankDeficientError, match="unidentifiable") as info:
        ida.excitation(basis, Y_b, SETTINGS["estimation"]["rank_tolerance"])
    named = set().union(*(d["combination"] for d in info.value.directions))
    assert {"joint_7.viscous", "joint_7.coulomb", "joint_7.static"} <= named
    assert "joint_7.viscous" in str(info.value)
    moving = basis.regressor(prior.regressor(*traj.sample(t), smooth=True))
    ida.excitation(basis, moving, SETTINGS["estimation"]["rank_tolerance"])  # moving: no error


@pytest.mark.parametrize("section, key, value, message", [
    ("base_parameters", "samples", 0, r"must be an integer in \[1, 1000000\], got 0"),
    ("base_parameters", "tolerance", 1.0, r"must be in \(0, 1\), got 1"),
    ("excitation", "harmonics", 2.5, "expected an integer"),
    ("excitation", "limit_fraction", 0.0, r"must be in \(0, 1\], got 0"),
    ("excitation", "home", [0.0] * 6, "needs 7 entries, got 6"),
    ("workspace", "min_radius", -0.1, "must be >= 0"),
    ("run", "periods", 0, r"must be an integer in \[1, 10000\]"),
    ("run", "damping", [1.0] * 6 + [float("nan")], "entry 6 must be > 0, got nan"),
    ("sensors", "torque_noise_fraction", 1.0, r"must be in \[0, 1\), got 1"),
    ("sensors", "filter_order", True, "expected an integer"),
    ("estimation", "prior_weight", -1.0, "must be >= 0, got -1"),  # was sqrt's 'math domain error'
    ("estimation", "max_evaluations", 0, r"must be an integer in \[1, 10000000\]"),  # was scipy's max_nfev
    ("estimation", "max_relative_std", -1.0, "must be > 0"),  # was accepted: nothing identifiable
    ("validation", "seed", -3, "must be an integer >= 0"),
    ("write_back", "tracking_factor", 0.5, "must be >= 1"),
])
def test_every_setting_is_refused_out_of_its_domain_naming_its_key(prior, section, key, value, message):
    table = {**SETTINGS, section: {**SETTINGS[section], key: value}}
    with pytest.raises(ValueError, match=rf"^arm\.{section}\.{key}: ({message})"):
        ida.read_settings(table, prior.dof)
    with pytest.raises(ValueError, match=rf"^arm\.{section}\.{key}: "):  # before any part of the pipeline runs
        ida.identify(prior, prior, table)


def test_a_missing_or_unknown_setting_is_refused_naming_it(prior):
    excitation = dict(SETTINGS["excitation"])
    del excitation["maxiter"]
    with pytest.raises(ValueError, match=r"^arm\.excitation\.maxiter: missing"):
        ida.read_settings({**SETTINGS, "excitation": excitation}, prior.dof)
    with pytest.raises(ValueError, match=r"^arm\.sensors\.cutoff: unknown key; allowed: \['cutoff_hz'"):
        ida.read_settings({**SETTINGS, "sensors": {**SETTINGS["sensors"], "cutoff": 5.0}}, prior.dof)
    with pytest.raises(ValueError, match=r"^arm\.run: expected a table, got float"):
        ida.read_settings({**SETTINGS, "run": 1.0}, prior.dof)
    read = ida.read_settings(SETTINGS, prior.dof)  # the defaults pass, converted
    assert read["run"]["natural_frequency"].shape == (7,) and isinstance(read["excitation"]["period"], float)


def test_inertia_key_of_the_toml_layout_is_checked():
    cfg = config.defaults("lwa3.toml")
    cfg["joints"][2]["inertia"] = [[1.0, 0.0], [0.0, 1.0]]
    with pytest.raises(ValueError, match=r"joints\[2\]\.inertia: expected 3 rows of 3"):
        Arm.from_dh_config(cfg)
    cfg["joints"][2]["inertia"] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 3.0]]
    with pytest.raises(ValueError, match="triangle"):
        Arm.from_dh_config(cfg)
    np.testing.assert_array_equal(Arm.from_toml(DATA / "lwa3.toml").dynamic_parameters(),
                                  Arm.lwa3().dynamic_parameters())


# ---- the scenario: the whole pipeline on the simulated LWA3 ------------------------------------------------
def test_scenario_meets_the_goals(run):
    result, m, _ = run
    assert m["n_base_parameters"] == result.metrics["n_base_parameters"] == 64  # the file holds the run's numbers
    assert m["condition_number_optimised"] < m["condition_number_initial"] / 10
    assert len(m["heldout_torque_rel_rms"]) == 7 and max(m["heldout_torque_rel_rms"]) < 0.05
    assert m["physically_consistent"] is True
    assert m["max_param_rel_error_identifiable"] < 0.25 and m["n_identifiable"] >= 20
    assert m["friction_rel_error"] < 0.15  # viscous and Coulomb, every joint
    assert m["wall_time_s"] > 0  # measured, never a pass/fail criterion (bench/ holds the speed figures)


def test_identified_model_files_reload_are_consistent_and_track(run, prior, basis):
    _, m, directory = run
    written = tomllib.loads((directory / "lwa3_identified.toml").read_text())
    for joint in written["joints"]:
        assert _consistent_links(joint["motor_mass"], joint["com"], joint["inertia"])
    from_toml = Arm.from_toml(directory / "lwa3_identified.toml")
    from_urdf = Arm.from_urdf(directory / "lwa3_identified.urdf", prior.base_link, prior.tip_link)
    np.testing.assert_allclose(from_urdf.inertial_parameters(), from_toml.inertial_parameters(), rtol=1e-12, atol=1e-15)
    truth, _ = identification.models(SETTINGS)
    # Its base parameters are far closer to the truth's than the prior's (median over those above 1 % of the
    # largest; measured 2.6 % and 16.7 %); the combinations the data do not determine stay at the prior.
    true_b = basis.of(truth.dynamic_parameters())
    big = np.abs(true_b) > 1e-2 * np.abs(true_b).max()
    gap = {name: np.median(np.abs(basis.of(model.dynamic_parameters())[big] - true_b[big]) / np.abs(true_b[big]))
           for name, model in (("identified", from_toml), ("prior", prior))}
    assert gap["identified"] < gap["prior"] / 3, gap
    track = m["tracking_max_error_rad"]
    assert track["identified"] <= SETTINGS["write_back"]["tracking_factor"] * track["truth"]
    assert track["identified"] <= track["prior"] / 10
