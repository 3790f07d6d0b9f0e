"""mobman run mrac: the seed's adaptive controller (chapters 4-5), acceptance."""
import json
import tomllib
from importlib import resources

import numpy as np
import pytest

from mobman import _core, cli, scenarios


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = tmp_path_factory.mktemp("mrac")
    return {mode: scenarios.run("mrac", out=out, mode=mode).metrics for mode in ["seed", "seed-exact", "seed-payload"]}


def test_seed_mode_meets_the_acceptance(runs):
    m = runs["seed"]
    assert m["m_true"] == 150.0 and m["I_true"] == 4.25
    assert m["t_converge_1pct_m_s"] < 20.0 and m["t_converge_1pct_I_s"] < 20.0
    assert m["m_error_pct"] < 1.0 and m["I_error_pct"] < 1.0
    assert m["step_settling_time_s"] < 2.0 and m["step_overshoot_pct"] < 5.0
    # r = x_d: the closed loop lags a ramp by 2 zeta / wn * v.
    assert m["final_tracking_error"]["x"] == pytest.approx(-2 * 0.707 / 10 * 0.1, abs=1e-4)


def test_prefilter_gives_exact_tracking(runs):
    assert max(abs(e) for e in runs["seed-exact"]["final_tracking_error"].values()) < 1e-9


def test_payload_estimates_reconverge(runs):
    m = runs["seed-payload"]
    assert m["m_true"] == 190.0
    assert m["m_error_pct"] < 0.1 and m["I_error_pct"] < 0.1
    assert m["t_reconverge_1pct_m_s"] < 15.0 and m["t_reconverge_1pct_I_s"] < 15.0
    # The seed's average of an unexcited x estimate and the y estimate stalls half-way.
    assert m["m_hat_final_seed_average"] == pytest.approx(170.0, abs=1.0)


def test_true_parameters_give_the_reference_model():
    cfg = tomllib.loads((resources.files("mobman") / "data" / "mrac.toml").read_text())
    log = _core.planar_step_response(cfg["plant"], cfg["controller"], 150.0, 4.25, 1.0, 5.0, 1e-3)
    wm = _core.ReferenceModel(10.0, 0.707)
    np.testing.assert_allclose(log["pose"][:, 0], wm.step_response(log["t"]), atol=1e-6)


def test_metrics_file_and_figures(tmp_path):
    assert cli.main(["run", "mrac", "--mode", "seed", "--out", str(tmp_path)]) == 0
    d = tmp_path / "mrac-seed"
    m = json.loads((d / "metrics.json").read_text())
    for key in ["m_true", "m_hat_final", "I_true", "I_hat_final", "m_error_pct", "I_error_pct",
                "t_converge_1pct_m_s", "t_converge_1pct_I_s", "rms_tracking_error", "step_settling_time_s",
                "step_overshoot_pct", "wall_time_s"]:
        assert key in m
    for fig in ["mrac_trajectory", "mrac_states", "mrac_errors", "mrac_parameters", "mrac_step"]:
        assert (d / f"{fig}.png").stat().st_size > 10_000


@pytest.mark.parametrize("toml, match", [
    ("[controller]\nmass_estimation = 'median'\n", "mass_estimation: expected"),
    ("[controller]\nzeta = 'high'\n", "'controller.zeta' must be float"),
    ("[mass_estimator]\ngamma = -1.0\n", "gamma"),
    ("[mass_estimator]\ninitial = 300.0\n", "initial: must lie inside"),
    ("[plant]\nmass = 0.0\n", "mass: must be finite and > 0"),
    ("[simulation]\nduration = 0.0\n", "simulation.duration"),
    ("[simulaton]\nduration = 1.0\n", "unknown key 'simulaton'"),
])
def test_bad_configs_are_refused_with_the_key(tmp_path, capsys, toml, match):
    cfg = tmp_path / "c.toml"
    cfg.write_text(toml)
    assert cli.main(["run", "mrac", "--config", str(cfg), "--out", str(tmp_path)]) == 2
    assert match in capsys.readouterr().err


def test_unknown_mode_is_refused(tmp_path, capsys):
    assert cli.main(["run", "mrac", "--mode", "bogus", "--out", str(tmp_path)]) == 2
    assert "--mode must be one of" in capsys.readouterr().err
