"""Skid-steer base from Python: parameters, kinematics, plant invariants,
references, the tracking simulation and the base-tracking scenario."""
import json
import re

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import mobman
from mobman import scenarios

SINE = dict(type="sine", start=[0.0, 0.0], speed=0.1, amplitude=1.0, wavenumber=1.0)
finite = st.floats(-3, 3, allow_nan=False)


@pytest.fixture(scope="module")
def base():
    return mobman.SkidSteer.rmp400()


def test_rmp400_parameters(base):
    p = base.params
    assert p["wheel_radius"] == 0.265 and p["half_track"] == 0.31          # Table 2.10
    assert p["torque_constant"] == 0.071 and p["gear_ratio"] == 24.0
    assert base.peak_wheel_torque == pytest.approx(0.071 * 24 * 70)
    assert base.normal_loads.sum() == pytest.approx(p["mass"] * p["gravity"])   # (3.94)


@pytest.mark.parametrize("key,value,message", [
    ("mass", -1.0, r"^geometry\.mass: must be in \[1e-06, 1000000\], got -1$"),
    ("mass", 1e300, r"^geometry\.mass: must be in \[1e-06, 1000000\], got 1e\+300$"),
    ("rear_axle", -0.2, r"^geometry\.rear_axle: must be in \[0, 1000\], got -0\.2$"),
    ("x_icr", 0.5, r"^friction\.x_icr: must be in \[-rear_axle, front_axle\]"),
    ("battery_voltage", float("nan"), r"^drive\.battery_voltage: must be > 0, got nan$"),
    ("armature_inductance", 0, r"^drive\.armature_inductance: must be > 0, got 0$"),
    ("massx", 1.0, r"^massx: unknown key; allowed: "),
])
def test_bad_parameters_name_the_key_and_its_range(base, key, value, message):
    """The key is named with its table in a vehicle file, the range from its declaration (BaseParams::fields)."""
    with pytest.raises(ValueError, match=message):
        base.with_params(**{key: value})


@pytest.mark.parametrize("value", ["big", True, 1j, None])
def test_a_parameter_of_another_type_is_a_type_error(base, value):
    with pytest.raises(TypeError, match=r"^geometry\.wheel_radius: expected real numbers"):
        base.with_params(wheel_radius=value)


def test_bad_files_refused(tmp_path, base):
    good = (mobman.config.DATA / "rmp400.toml").read_text()
    f = tmp_path / "v.toml"
    f.write_text(good.replace("[drive]", "[drive]\nbogus = 1.0"))
    with pytest.raises(ValueError, match=f"^{re.escape(str(f))}: drive\\.bogus: unknown key"):
        mobman.SkidSteer.from_toml(f)
    f.write_text(good + "\n[tyres]\nx = 1\n")
    with pytest.raises(ValueError, match=r"tyres: unknown key; allowed: drive, friction, geometry"):
        mobman.SkidSteer.from_toml(f)
    f.write_text(good.replace("gear_ratio = 24.0", ""))
    with pytest.raises(ValueError, match=r"drive\.gear_ratio: missing"):
        mobman.SkidSteer.from_toml(f)
    f.write_text(good.replace("gear_ratio = 24.0", "gear_ratio = true"))  # a bool is not a number
    with pytest.raises(ValueError, match=r"drive\.gear_ratio: expected a number, got True"):
        mobman.SkidSteer.from_toml(f)
    f.write_text(good.replace("[drive]", "drive = 3\n[drive_]"))
    with pytest.raises(ValueError):
        mobman.SkidSteer.from_toml(f)
    assert mobman.SkidSteer.from_toml(mobman.config.DATA / "rmp400.toml").params == base.params


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -float("inf"), -1e300, 1e300, True, "1", [1.0]],
                         ids=repr)
def test_every_vehicle_key_names_itself_as_written(base, bad):
    """Generic over the declarations: any key of any table, set to a value outside every domain (or of another
    type), is refused under 'where.table.key'. 1e300 is refused by the bounded domains and the cross-field rules;
    where it is a valid value (a gain without an upper bound) nothing is claimed."""
    tables = base.to_dict()
    for table, keys in tables.items():
        for key in keys:
            t = {name: dict(values) for name, values in tables.items()}
            t[table][key] = bad
            try:
                mobman.SkidSteer.from_config(t, "vehicle")
            except ValueError as e:
                assert str(e).startswith(f"vehicle.{table}.{key}: "), str(e)
                assert "must be" in str(e) or "expected" in str(e), str(e)
            else:
                assert bad == 1e300, f"{table}.{key} = {bad!r} accepted"


def test_vehicle_tables_round_trip(base):
    tables = base.to_dict()
    assert sorted(tables) == ["drive", "friction", "geometry"] and tables["geometry"]["mass"] == base.params["mass"]
    assert mobman.SkidSteer.from_config(tables).params == base.params
    tables["friction"]["mu_lateral"] = -1.0
    with pytest.raises(ValueError, match=r"^vehicle\.friction\.mu_lateral: must be > 0, got -1$"):
        mobman.SkidSteer.from_config(tables, "vehicle")


@given(finite, finite)
def test_wheel_speeds_invert_body_velocity(v, w):
    base = mobman.SkidSteer.rmp400()
    ws = base.wheel_speeds(v, w)
    np.testing.assert_allclose(base.body_velocity(ws[0], ws[1]), [v, w], atol=1e-12)


def test_kinematics_broadcast_and_validate(base):
    assert base.wheel_speeds(np.zeros((4, 5)), 1.0).shape == (4, 5, 2)
    with pytest.raises(ValueError, match="finite"):
        base.wheel_speeds(np.nan, 1.0)
    with pytest.raises(TypeError, match="^w_left: expected real numbers"):
        base.body_velocity("a", 1.0)
    # A turn on the spot: opposite wheel speeds, ICR at (x_ICR, 0), turning radius 0 (3.62 corrected).
    wl, wr = base.wheel_speeds(0.0, 1.0)
    assert wl == pytest.approx(-wr)
    assert mobman.base._core.turning_radius(wr, wl, 0.62) == 0.0
    for track, match in ((-0.62, r"^track: must be > 0, got "), (0.0, r"^track: must be > 0, got "),
                         (np.nan, r"^track: values must be finite"), (np.inf, r"^track: values must be finite")):
        with pytest.raises(ValueError, match=match):
            mobman.base._core.turning_radius(wr, wl, track)
    with pytest.raises(ValueError, match=r"^v_inner: values must be finite"):
        mobman.base._core.turning_radius(wr, np.nan, 0.62)
    np.testing.assert_allclose(base.icr(0.0, 0.0, 1.0), [0.0, 0.0])
    np.testing.assert_allclose(base.icr(1.0, -0.1, 0.5), [0.2, 2.0])
    assert np.isnan(base.icr(1.0, 0.0, 0.0)).all()   # straight line: ICR at infinity


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(-2, 2, allow_nan=False), min_size=8, max_size=8))
def test_free_body_plant_without_input_only_loses_energy(x):
    """dE/dt <= 0 at any state with zero voltage: friction and armature resistance only dissipate."""
    base = mobman.SkidSteer.rmp400()
    p = base.params
    s = np.array(x) * [1, 1, 3, 1, 1, 2, 30, 30]
    d = base.free_body_derivative(s, [0.0, 0.0])
    dE = (p["mass"] * (s[3] * d[3] + s[4] * d[4]) + p["yaw_inertia"] * s[5] * d[5]
          + 2 * p["armature_inductance"] * (s[6] * d[6] + s[7] * d[7]))
    assert dE <= 1e-9


@settings(max_examples=50, deadline=None)
@given(st.floats(0.5, 100.0))
def test_reference_derivatives_are_analytic(t):
    base = mobman.SkidSteer.rmp400()
    ref = dict(type="figure_eight", centre=[0.0, 0.0], amplitude=3.0, period=60.0)
    h = 1e-5
    s = base.reference(ref, np.array([t - h, t, t + h]))
    np.testing.assert_allclose((s["q"][2, :2] - s["q"][0, :2]) / (2 * h), s["q_dot"][1, :2], atol=1e-7)
    np.testing.assert_allclose((s["q_dot"][2] - s["q_dot"][0]) / (2 * h), s["q_ddot"][1], atol=1e-6)
    np.testing.assert_allclose((s["eta"][2] - s["eta"][0]) / (2 * h), s["eta_dot"][1], atol=1e-6)
    assert s["eta"][1, 0] > 0   # v_d > 0 (3.126)


def test_straight_driving_has_zero_lateral_slip(base):
    log = base.simulate(dict(type="line", start=[0, 0], heading=0.3, speed=0.5), 10.0, initial_pose=[0, 0, 0.3])
    assert log["status"] == "ok"
    assert np.abs(log["lateral_slip"]).max() < 1e-12
    assert np.abs(log["body_velocity"][:, 1]).max() < 1e-12
    assert np.abs(log["tracking_error"][-1]).max() < 1e-6


def test_seed_sine_error_converges(base):
    log = base.simulate(SINE, 100.0, initial_pose=[0.0, -0.2, 0.0])
    e = np.hypot(*log["tracking_error"][:, :2].T)
    t = log["t"]
    assert e[0] == pytest.approx(0.2)
    assert e[(t >= 10) & (t < 20)].max() < 0.02 * e[0]
    assert e[t >= 20].max() < 2e-3
    assert np.abs(log["wheel_torque"]).max() <= base.peak_wheel_torque + 1e-9   # saturation respected


def test_simulate_refuses_bad_input(base):
    with pytest.raises(ValueError, match=r"reference\.(radius|speed|phase|ccw): missing"):
        base.simulate(dict(type="circle", centre=[0, 0]), 1.0)
    with pytest.raises(ValueError, match="reference.colour: unknown key"):
        base.simulate(dict(SINE, colour=1), 1.0)
    with pytest.raises(ValueError, match=r"controller\.k_z: unknown key"):
        base.simulate(SINE, 1.0, gains=dict(k_z=1.0))
    with pytest.raises(ValueError, match="controller.k_y"):
        base.simulate(SINE, 1.0, gains=dict(k_y=-1.0))
    with pytest.raises(ValueError, match="^plant: expected one of 'free_body', 'constrained'"):
        base.simulate(SINE, 1.0, plant="hovercraft")
    with pytest.raises(ValueError, match="initial_pose"):
        base.simulate(SINE, 1.0, initial_pose=[0, 0])


def test_base_tracking_scenario(tmp_path):
    cfg = tmp_path / "c.toml"
    cfg.write_text('duration = 30.0\nsettle_time = 15.0\nreference = "circle"\n[model]\nmass_scale = 1.1\n')
    result = scenarios.run("base-tracking", config=cfg, out=tmp_path)
    m = json.loads((tmp_path / "base-tracking" / "metrics.json").read_text())
    assert {k: m[k] for k in result.metrics} == json.loads(json.dumps(result.metrics))  # the run's numbers
    # Bounds that hold by construction: RMS within the maximum, the drive's limits
    # (peak wheel torque, 70 A peak current, two 72 V batteries a side).
    base = mobman.SkidSteer.rmp400()
    assert m["initial_position_error_m"] == pytest.approx(0.2)  # the circle starts 0.2 m away
    assert 0 < m["rms_position_error_m"] < m["max_position_error_m"]
    assert m["rms_position_error_after_settle_m"] < m["max_position_error_after_settle_m"] < 0.01
    assert m["continuous_wheel_torque_Nm"] < m["max_wheel_torque_Nm"] <= base.peak_wheel_torque + 1e-9
    assert m["max_current_A"] <= 70.0 + 1e-6 and m["max_voltage_V"] <= 144.0
    assert 0 < m["max_lateral_slip_after_settle_mps"] < m["max_lateral_slip_mps"]  # the circle skids
    assert m["wall_time_s"] > m["simulation_wall_time_s"] > 0
    # The deterministic run's figures (1 kHz, RK4), to 1e-3.
    assert [m[k] for k in ["rms_position_error_m", "max_position_error_m", "rms_heading_error_rad",
                           "max_wheel_torque_Nm", "max_current_A", "max_voltage_V", "max_lateral_slip_mps",
                           "constraint_residual_rms", "x_icr_median_m"]] == pytest.approx(
        [0.0285787, 0.2119457, 0.0911476, 118.5066, 69.5461, 43.3727, 0.975625, 0.0402496, 0.0806017], rel=1e-3)
    assert m["reference"] == "circle"
    assert m["max_position_error_after_settle_m"] < 0.01
    assert len(result.figures) == 5 and all((tmp_path / "base-tracking" / f).exists() for f in
                                            ["base_path.png", "base_states.png", "base_errors.png",
                                             "base_torques.png", "base_icr.png"])


def test_reference_from_file(tmp_path):
    ref = tmp_path / "ref.toml"
    ref.write_text('type = "waypoints"\nt = [0.0, 10.0, 20.0]\npoints = [[0.0, 0.0], [2.0, 1.0], [4.0, 0.0]]\n'
                   'start_velocity = [0.2, 0.0]\nend_velocity = [0.2, 0.0]\nmin_speed = 0.01\n')
    cfg = tmp_path / "c.toml"
    cfg.write_text(f'duration = 20.0\nsettle_time = 10.0\nreference = "file"\nreference_file = "{ref}"\n'
                   'initial_pose = [0.0, 0.0, 0.0]\n')
    scenarios.run("base-tracking", config=cfg, out=tmp_path)
    cfg.write_text('duration = 30.0\nreference = "file"\n' f'reference_file = "{ref}"\n')
    with pytest.raises(ValueError, match="^duration: the reference ends"):
        scenarios.run("base-tracking", config=cfg, out=tmp_path)


@pytest.mark.parametrize("text,message", [
    ("durration = 1.0\n", "unknown key 'durration'"),
    ('reference = "spiral"\n', "^reference: must be one of"),
    ("[controller]\nk_x = -1.0\n", "controller.k_x"),
    ("[model]\nmass_scale = 0.0\n", "model.mass_scale"),
    ("[references.circle]\nradius = -2.0\n", None),
])
def test_bad_configs_refused(tmp_path, text, message):
    cfg = tmp_path / "c.toml"
    cfg.write_text(('reference = "circle"\n' if message is None else "") + text)
    with pytest.raises(ValueError, match=message or r"^references\.circle\.radius"):
        scenarios.run("base-tracking", config=cfg, out=tmp_path)
