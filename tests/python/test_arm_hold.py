"""mobman run arm-hold: a scenario put together in Python (mobman.sim.run). PD + gravity holds the
pose; against a constant torque it leaves exactly the steady error -T_d / K_P of its gains."""
import numpy as np
import pytest

from mobman import scenarios


def _run(tmp_path, toml=""):
    cfg = tmp_path / "c.toml"
    cfg.write_text(toml)
    return scenarios.run("arm-hold", config=cfg, out=tmp_path).metrics


def test_steady_error_is_the_disturbance_over_the_stiffness(tmp_path):
    m = _run(tmp_path)
    predicted = np.array(m["predicted_steady_joint_error_rad"])
    assert np.abs(predicted).max() > 0.02  # the default load bends the shoulder and elbow visibly
    np.testing.assert_allclose(m["steady_joint_error_rad"], predicted, rtol=0, atol=1e-7)  # the wrist still settles
    assert m["flange_offset_m"] > 0.01 and max(m["max_torque_ratio"]) < 1.0


def test_without_a_disturbance_the_pose_is_held(tmp_path):
    m = _run(tmp_path, "[plant]\ndisturbance_bias = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]\n")
    assert np.abs(m["steady_joint_error_rad"]).max() < 1e-7 and m["flange_offset_m"] < 1e-7


def test_an_unreachable_pose_is_refused(tmp_path):
    with pytest.raises(ValueError, match="hold: the pose is out of reach"):
        _run(tmp_path, "[hold]\nposition = [2.0, 0.0, 0.3]\n")
