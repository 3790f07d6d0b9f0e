"""mobman.Arm: the packaged LWA3, shapes, batches and refusal of bad input."""
import numpy as np
import pytest

import mobman
from conftest import random_q


def test_lwa3_flange_at_zero(lwa3):
    T = lwa3.fk(np.zeros(7))
    assert T.shape == (4, 4)
    np.testing.assert_allclose(T[:3, 3], [0.0, 0.0, 1.2902], atol=1e-15)
    np.testing.assert_allclose(T[:3, :3], np.eye(3), atol=1e-15)


def test_lwa3_properties(lwa3):
    assert lwa3.dof == 7
    assert lwa3.mass == pytest.approx(14.6 + 3.313, abs=1e-12)  # Tables 2.5 + 2.7
    lo, hi = lwa3.joint_limits
    np.testing.assert_allclose(hi, [6.25, 1.97, 6.25, 1.97, 6.25, 1.97, 6.25])
    np.testing.assert_allclose(lo, -hi)
    np.testing.assert_allclose(np.degrees(lwa3.velocity_limits), [25, 25, 24, 24, 25, 25, 50])
    np.testing.assert_allclose(lwa3.torque_limits, [370, 370, 176, 176, 41.6, 41.6, 9.6])
    np.testing.assert_allclose(lwa3.nominal_torque_limits, [210, 210, 81.5, 81.5, 20.1, 20.1, 4.5])
    assert lwa3.stretched_reach == pytest.approx(1.2902)
    assert lwa3.dh.shape == (7, 4)


def test_batches_are_leading_dimensions(lwa3):
    Q = random_q(lwa3, 12).reshape(3, 4, 7)
    assert lwa3.fk(Q).shape == (3, 4, 4, 4)
    assert lwa3.jacobian(Q).shape == (3, 4, 6, 7)
    assert lwa3.frames(Q).shape == (3, 4, 8, 4, 4)
    assert lwa3.com(Q).shape == (3, 4, 3)
    flat = Q.reshape(-1, 7)
    for k in range(12):
        np.testing.assert_array_equal(lwa3.fk(Q).reshape(-1, 4, 4)[k], lwa3.fk(flat[k]))
        np.testing.assert_array_equal(lwa3.jacobian(Q).reshape(-1, 6, 7)[k], lwa3.jacobian(flat[k]))


def test_lists_and_integers_are_accepted(lwa3):
    np.testing.assert_array_equal(lwa3.fk([0, 0, 0, 0, 0, 0, 0]), lwa3.fk(np.zeros(7)))
    np.testing.assert_array_equal(lwa3.fk(np.zeros(7, dtype=np.int32)), lwa3.fk(np.zeros(7)))
    q = random_q(lwa3, 1)[0]
    np.testing.assert_array_equal(lwa3.fk(np.asfortranarray(np.stack([q, q]))[:, :])[1], lwa3.fk(q))
    np.testing.assert_array_equal(lwa3.fk(np.stack([q, q])[::-1][0]), lwa3.fk(q))


def test_frames_end_at_the_flange(lwa3):
    q = random_q(lwa3, 5)
    F = lwa3.frames(q)
    np.testing.assert_allclose(F[:, -1], lwa3.fk(q), atol=1e-15)
    np.testing.assert_allclose(F[:, 0], np.broadcast_to(np.eye(4), (5, 4, 4)), atol=1e-15)


@pytest.mark.parametrize("method", ["fk", "frames", "jacobian", "com"])
@pytest.mark.parametrize("bad, match", [
    (np.zeros(6), r"q: expected shape \(\.\.\.,7\), got \(6,\)"),
    (np.zeros((3, 8)), r"q: expected shape"),
    (np.zeros(()), r"q: expected shape"),
    ([0.0] * 6 + [np.nan], "finite"),
    ([0.0] * 6 + [np.inf], "finite"),
])
def test_bad_q_is_refused(lwa3, method, bad, match):
    with pytest.raises(ValueError, match=match):
        getattr(lwa3, method)(bad)


@pytest.mark.parametrize("method", ["fk", "frames", "jacobian", "com"])
@pytest.mark.parametrize("bad, match", [
    (np.zeros(7, dtype=complex), "q: expected real numbers.*complex128"),
    (np.zeros(7, dtype=bool), "q: expected real numbers.*bool"),
    (["a"] * 7, "q: expected real numbers.*<U1"),
    ("not an array", "q: expected real numbers.*<U12"),
    (None, "q: expected real numbers.*None"),
])
def test_q_of_another_type_is_a_type_error(lwa3, method, bad, match):
    with pytest.raises(TypeError, match=match):
        getattr(lwa3, method)(bad)


def test_bad_jacobian_frame(lwa3):
    with pytest.raises(ValueError, match="frame: expected 'base' or 'ee'"):
        lwa3.jacobian(np.zeros(7), frame="world-ish")


def test_model_error_is_value_error():
    assert issubclass(mobman.ModelError, ValueError)


def _joint(**over):
    j = dict(name="j", link="l", mass=1.0, com=[0, 0, 0.1], inertia=np.diag([0.01, 0.01, 0.01]), lower=-1, upper=1)
    j.update(over)
    return j


@pytest.mark.parametrize("over, match", [
    (dict(mass=-1.0), r"joints\[0\] \(j\)\.link\.mass: must be > 0"),
    (dict(mass=float("nan")), "mass: must be finite"),
    (dict(inertia=np.diag([1.0, 1.0, 3.0])), "triangle inequality"),
    (dict(inertia=np.diag([1.0, -1.0, 1.0])), "positive definite"),
    (dict(inertia=np.zeros((2, 2))), r"inertia: expected shape"),
    (dict(com=[0, 0]), r"com: expected shape"),
    (dict(lower=2.0), "lower: must be < upper"),
    (dict(velocity=0.0), "velocity: must be > 0"),
    (dict(torque_peak=-3.0), "torque_peak: must be > 0"),
    (dict(color="red"), "unknown key 'color'"),
])
def test_bad_model_fields_are_named(over, match):
    with pytest.raises(ValueError, match=match):
        mobman.Arm.from_dh_table("x", np.array([[0.1, 0.0, 0.0, 0.0]]), [_joint(**over)])


@pytest.mark.parametrize("value", ["heavy", True, 1j, None])
def test_a_model_field_of_another_type_is_a_type_error(value):
    with pytest.raises(TypeError, match=r"^joints\[0\]\.mass: expected real numbers"):
        mobman.Arm.from_dh_table("x", np.array([[0.1, 0.0, 0.0, 0.0]]), [_joint(mass=value)])


def test_dh_table_shape_is_checked():
    with pytest.raises(ValueError, match=r"dh: expected shape"):
        mobman.Arm.from_dh_table("x", np.zeros((1, 3)), [_joint()])
    with pytest.raises(ValueError, match="one row per joint"):
        mobman.Arm.from_dh_table("x", np.zeros((2, 4)), [_joint()])


def test_bad_data_file_keys_are_named():
    import tomllib
    from importlib import resources
    with (resources.files("mobman") / "data" / "lwa3.toml").open("rb") as f:
        cfg = tomllib.load(f)
    cfg["joints"][2]["mass"] = 3.0
    with pytest.raises(ValueError, match=r"joints\[2\]: unknown key"):
        mobman.Arm.from_dh_config(cfg)
    del cfg["joints"][2]["mass"]
    cfg["joints"][2]["module"] = "PRL999"
    with pytest.raises(ValueError, match=r"joints\[2\]\.module: unknown module"):
        mobman.Arm.from_dh_config(cfg)
    cfg["joints"][2]["module"] = "PRL100"
    cfg["joints"][2]["d"] = "far"
    with pytest.raises(ValueError, match=r"joints\[2\]\.d: expected a finite number"):
        mobman.Arm.from_dh_config(cfg)


def test_require_within_limits_names_the_joint_and_its_limits(lwa3):
    lower, upper = lwa3.joint_limits
    lwa3.require_within_limits(upper, "q")
    lwa3.require_within_limits(lower.tolist())
    q = np.zeros(7)
    q[3] = np.nextafter(lower[3], -np.inf)
    with pytest.raises(ValueError, match=r"^pose_q: joint 4 \(joint_4\) at .* rad is outside its limits \[") as err:
        lwa3.require_within_limits(q, "pose_q")
    assert f"{upper[3]:g}" in str(err.value)
    for bad in (np.full(7, np.nan), np.full(7, np.inf)):
        with pytest.raises(ValueError, match="^q: joint 1"):
            lwa3.require_within_limits(bad)
    with pytest.raises(ValueError, match=r"^q: must have shape \(7,\)"):
        lwa3.require_within_limits(np.zeros((2, 7)))
    with pytest.raises(ValueError, match="^q: must have 7 entries, got 6"):
        lwa3.require_within_limits(np.zeros(6))
