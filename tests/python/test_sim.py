"""Putting a plant, a controller and a reference together from Python (mobman.sim.run) and the typed
options that configure them: the same run as the C++ experiment, clear refusals, one result convention."""
import numpy as np
import pytest

import mobman
from mobman import config, control, experiments, plants, references, sim

SINE = dict(type="sine", start=[0.0, 0.0], speed=0.1, amplitude=1.0, wavenumber=1.0)


def _base_parts():
    base = mobman.SkidSteer.rmp400()
    c = config.defaults("base_tracking.toml")["controller"]
    gains = control.BaseTrackingGains.from_dict(c, "controller")
    return base, gains


def test_composed_run_is_the_experiment():
    base, gains = _base_parts()
    reference = base.trajectory(SINE)
    loop = sim.LoopSettings.for_duration(5.0, 1e-3)
    ctl = control.BaseTrackingController(base, gains.kinematic, gains.velocity, loop.dt)
    x0 = plants.FreeBodyPlant.state([0.0, -0.2, 0.0], [0.0, 0.0, 0.0])
    composed = sim.run(plants.FreeBodyPlant(base), ctl, reference, x0, loop)
    options = experiments.BaseTrackingOptions(duration=5.0, dt=1e-3, plant="free_body", initial_pose=[0.0, -0.2, 0.0],
                                              initial_velocity=[0.0, 0.0, 0.0], controller=gains)
    ran = experiments.run_base_tracking(base, base, reference, options)
    assert composed.status == ran.status == "ok" and composed.steps_done == ran.steps_done == 5000
    a, b = composed.log, ran.log
    assert set(a) == set(b) and {"t", "pose", "reference_pose", "velocity_command", "voltage"} <= set(a)
    for k in a:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)
    np.testing.assert_array_equal(composed.final_state, ran.final_state)
    assert composed.t_end == pytest.approx(5.0)


def test_continuous_controller_is_integrated_with_the_plant():
    cfg = config.load("mrac.toml")
    from mobman.scenarios import mrac
    plant = mrac.planar_plant(cfg, False)
    ctl = control.PlanarMrac(mrac.planar_controller(cfg, cfg["controller"]))
    reference = references.BaseTrajectory.from_dict(cfg["reference"])
    loop = sim.LoopSettings.for_duration(2.0, 1e-3)
    composed = sim.run(plants.DecoupledPlanarPlant(plant), ctl, reference, np.zeros(6), loop)
    ran = experiments.run_planar_mrac(plant, mrac.planar_controller(cfg, cfg["controller"]), reference,
                                      mrac.planar_run(dict(cfg, simulation=dict(cfg["simulation"], duration=2.0))))
    for k in ("pose", "estimates", "input"):
        np.testing.assert_array_equal(composed.log[k], ran.log[k], err_msg=k)
    assert composed.final_state.shape == (6 + 21,)  # plant state and the controller's filters and estimates


def test_parts_that_do_not_fit_are_refused():
    base, gains = _base_parts()
    ctl = control.BaseTrackingController(base, gains.kinematic, gains.velocity, 1e-3)
    arm_plant = plants.ArmPlant(mobman.Arm.lwa3())
    loop = sim.LoopSettings.for_duration(1.0, 1e-3)
    with pytest.raises(TypeError, match="BaseTrackingController cannot drive a ArmPlant along a BaseTrajectory"):
        sim.run(arm_plant, ctl, base.trajectory(SINE), np.zeros(14), loop)
    with pytest.raises(TypeError, match="plant: SkidSteer is not a plant"):
        sim.run(base, ctl, base.trajectory(SINE), np.zeros(8), loop)
    with pytest.raises(ValueError, match="initial_state: expected shape"):
        sim.run(plants.FreeBodyPlant(base), ctl, base.trajectory(SINE), np.zeros(7), loop)


def test_a_diverging_run_reports_where_it_stopped():
    # RK4 at 50 ms on the arm's 200 rad/s wrist loop: unstable, the state blows up.
    arm = mobman.Arm.lwa3().with_friction_smoothing(0.05)
    path = references.ArmPathOptions(centre=[0.42, -0.1, 0.25], velocity=[0, 0, 0], amplitude=[0, 0, 0],
                                     phase=[0, 0, 0], angular_frequency=0.0, orientation_rpy=[0.0, np.pi, 0.0],
                                     initial_guess=[0.0, 0.5, 0.0, 1.2, 0.0, 1.2, 0.0], ik_weights=[1.0] * 7)
    loop = sim.LoopSettings.for_duration(20.0, 0.05)
    reference = references.JointReference(arm, path, 0.0, loop.dt, loop.steps)
    q = reference.sample(0.0)["q"]
    ctl = control.ComputedTorque(arm, [200.0] * 7, [1.0] * 7)
    run = sim.run(plants.ArmPlant(arm), ctl, reference, plants.ArmPlant.state(q - 0.1, np.zeros(7)), loop)
    assert run.status == "non_finite" and not run.ok
    assert 0 < run.steps_done < loop.steps and run.t_end == pytest.approx(run.steps_done * loop.dt)
    assert len(run.log["t"]) == run.steps_done


def test_options_are_typed_and_name_the_key():
    g = control.KinematicTrackingGains(k_x=2.0, k_y=50.0, k_theta=10.0)
    assert g.to_dict() == {"k_x": 2.0, "k_y": 50.0, "k_theta": 10.0}
    assert control.KinematicTrackingGains.from_dict(g.to_dict()).to_dict() == g.to_dict()
    assert g.replace(k_y=20.0).k_y == 20.0 and g.k_y == 50.0
    with pytest.raises(ValueError, match=r"^k_theta: missing"):
        control.KinematicTrackingGains(k_x=2.0, k_y=50.0)
    with pytest.raises(ValueError, match=r"^gains\.k_z: unknown key; allowed: k_theta, k_x, k_y"):
        control.KinematicTrackingGains.from_dict(dict(g.to_dict(), k_z=1.0), "gains")
    with pytest.raises(ValueError, match=r"^k_x: expected a number, got True"):
        g.replace(k_x=True)
    with pytest.raises(ValueError, match=r"^k_y: must be > 0, got -1"):
        g.k_y = -1.0
    assert g.k_y == 50.0  # a refused assignment changes nothing
    s = sim.SimulationOptions(duration=1.0, dt=1e-3)  # substeps and integrator: declared neutral defaults
    assert s.substeps == 1 and s.integrator == "rk4" and s.loop().steps == 1000
    with pytest.raises(ValueError, match=r"^integrator: expected one of 'rk4', 'semi_implicit_euler'"):
        s.replace(integrator="euler")
    with pytest.raises(ValueError, match=r"^substeps: expected an integer, got 1.5"):
        s.replace(substeps=1.5)
    consistent = config.defaults("mrac.toml")["consistent"]
    with pytest.raises(ValueError, match=r"^consistent\.controller\.estimator\.initial: must have as many entries"):
        control.VelocityMracOptions.from_dict(dict(consistent["controller"],
                                                   estimator=dict(consistent["estimator"], gamma=[1.0])),
                                              "consistent.controller")


# ---- simulation length (issue 15): 64-bit step counts, a stated cap, the time reached ---------------------------

def test_the_issues_long_run_is_refused_not_wrapped():
    # 4294967.396 s at 1 ms = 2^32 + 100 periods: a 32-bit count ran 100 of them and said "ok".
    base = mobman.SkidSteer.rmp400()
    with pytest.raises(ValueError, match=r"^duration: duration / dt = 4294967\.396 s / 0\.001 s = 4294967396 control "
                                         r"periods, more than the cap of 10000000 \(sim::kMaxSteps\)"):
        base.simulate(SINE, 4294967.396)


@pytest.mark.parametrize("n", [2**31 - 1, 2**31, 2**31 + 1, 2**32 - 1, 2**32, 2**32 + 100, 2**32 + 2**31,
                               2**32 + 2**31 + 1, 2**33 + 5])
def test_step_counts_around_two_to_the_31_and_32_do_not_wrap(n):
    with pytest.raises(ValueError, match=rf"^simulation\.duration: .* = {n} control periods, more than the cap"):
        sim.SimulationOptions.from_dict(dict(duration=float(n), dt=1.0), "simulation")
    with pytest.raises(ValueError, match=rf"^loop\.steps: must be an integer in \[1, 10000000\], got {n}$"):
        sim.LoopSettings.from_dict(dict(dt=1.0, steps=n), "loop")


def test_the_cap_is_stated_and_inclusive():
    assert sim.MAX_STEPS == 10_000_000
    assert sim.LoopSettings.for_duration(sim.MAX_STEPS * 1e-3, 1e-3).steps == sim.MAX_STEPS  # counted, not run
    with pytest.raises(ValueError, match="more than the cap"):
        sim.LoopSettings.for_duration((sim.MAX_STEPS + 1) * 1e-3, 1e-3)
    # for_duration's arguments are named as they are (not as a [simulation] table's keys)
    with pytest.raises(ValueError, match=r"^duration: must be >= dt = 0\.001 s, got 0\.0005$"):
        sim.LoopSettings.for_duration(0.0005, 1e-3)
    with pytest.raises(ValueError, match=r"^duration: must be > 0, got -2147483\.548$"):
        sim.LoopSettings.for_duration(-2147483.548, 1e-3)


def test_a_joint_reference_grid_past_the_cap_is_refused_before_it_is_built():
    arm = mobman.Arm.lwa3()
    path = references.ArmPathOptions(centre=[0.42, -0.1, 0.25], velocity=[0, 0, 0], amplitude=[0, 0, 0],
                                     phase=[0, 0, 0], angular_frequency=0.0, orientation_rpy=[0.0, np.pi, 0.0],
                                     initial_guess=[0.0] * 7, ik_weights=[1.0] * 7)
    with pytest.raises(ValueError, match=r"^steps: must be an integer in \[1, 10000000\], got 4294967297"):
        references.JointReference(arm, path, 0.0, 1e-3, 2**32 + 1)


def test_every_result_reports_the_time_reached():
    log = mobman.SkidSteer.rmp400().simulate(SINE, 0.25)
    assert log["status"] == "ok" and log["t_end"] == pytest.approx(0.25) and len(log["t"]) == 250
