"""mobman.viewer without a browser: the scene's sizes from the model data, the poses against FK,
the downsampling, the page's contents, bad input, the scenarios' replay.html and `mobman replay`.
The page in a real browser: test_viewer_browser.py."""
import json
import re
import tomllib
from importlib import resources

import numpy as np
import pytest

import mobman
from mobman import cli, scenarios, viewer
from mobman.viewer import scene
from mobman.viewer.robots import Figure


def test_link_diameters_are_the_lwa3_modules():
    cfg = tomllib.loads((resources.files("mobman") / "data" / "lwa3.toml").read_text())
    expected = [cfg["modules"][j["module"]]["diameter"] for j in cfg["joints"]]
    assert viewer.scene.link_diameters(mobman.Arm.lwa3()) == pytest.approx(expected, rel=1e-12)


def test_housings_are_sized_and_placed_on_the_joint_axes(lwa3):
    drawing = Figure(lwa3).drawing
    diameters = scene.link_diameters(lwa3)
    frames = lwa3.frames(np.zeros(lwa3.dof))
    for i in range(1, lwa3.dof + 1):
        housing = drawing.nodes[f"robot/arm/link_{i}"][0]
        assert housing.kind == "cylinder" and housing.size == pytest.approx((diameters[i - 1],) * 2)
        joint_in_link = np.linalg.inv(frames[i]) @ frames[i - 1]
        np.testing.assert_allclose(housing.pose[:3, 3], joint_in_link[:3, 3], atol=1e-12)
        np.testing.assert_allclose(housing.pose[:3, 2], joint_in_link[:3, 2], atol=1e-12)


def test_base_is_sized_from_its_parameters():
    base = mobman.SkidSteer.rmp400()
    p = base.params
    drawing = Figure(base).drawing
    chassis = drawing.nodes["robot/base/chassis"][0]
    assert chassis.size[0] == pytest.approx(p["rear_axle"] + p["front_axle"] + 2 * p["wheel_radius"])
    centres = np.array([drawing.placements[f"robot/base/wheel_{k}"][:3, 3] for k in range(1, 5)])
    np.testing.assert_allclose(np.abs(centres), [[p["rear_axle"], p["half_track"], p["wheel_radius"]],
                                                 [p["front_axle"], p["half_track"], p["wheel_radius"]]] * 2)
    tyre = drawing.nodes["robot/base/wheel_1"][0]
    assert tyre.size[1] == pytest.approx(2 * p["wheel_radius"])


def test_flange_node_is_the_fk_of_the_arm_and_of_the_mobile_manipulator(lwa3):
    q = np.random.default_rng(1).uniform(-1, 1, (5, 7))
    figure = Figure(lwa3)
    np.testing.assert_allclose(figure.poses({"q": q})[figure.flange], lwa3.fk(q), atol=1e-12)
    mm = mobman.MobileManipulator.lwa3_rmp400()
    Q = np.column_stack([np.random.default_rng(2).uniform(-3, 3, (5, 3)), q])
    figure = Figure(mm)
    poses = figure.poses({"q": Q})
    world = poses["robot"] @ figure.drawing.placements["robot/arm"] @ poses[figure.flange]
    np.testing.assert_allclose(world, mm.fk(Q), atol=1e-12)
    at_2 = scene.world_poses(figure.drawing, {k: v[2] for k, v in poses.items()})
    np.testing.assert_allclose(at_2[figure.flange], mm.fk(Q[2]), atol=1e-12)


def test_wheels_spin_by_the_integral_of_their_speed():
    base = mobman.SkidSteer.rmp400()
    t = np.linspace(0.0, 2.0, 2001)
    log = {"t": t, "pose": np.zeros((len(t), 3)), "wheel_speed": np.column_stack([np.full_like(t, 1.0), 2.0 * t])}
    motion = viewer._motion(Figure(base), log, t)
    np.testing.assert_allclose(motion["wheel_angle"][-1], [2.0, 4.0], rtol=1e-9)
    poses = Figure(base).poses(motion)
    R = poses["robot/base/wheel_3"][-1, :3, :3]  # right side: 4 rad about the axle (y)
    assert np.arctan2(R[0, 2], R[0, 0]) == pytest.approx(4.0 - 2 * np.pi)


def test_display_indices_sample_at_the_display_rate():
    t = np.arange(0.0, 10.0 + 5e-4, 1e-3)
    index = viewer.display_indices(t, 30.0)
    assert len(index) == 301 and index[-1] == len(t) - 1
    assert np.diff(t[index[:-1]]) == pytest.approx(np.full(299, 1 / 30), abs=1e-3)


def _mm_log(mm, duration=4.0):
    t = np.arange(0.0, duration + 5e-4, 1e-3)
    q_a = 0.4 * np.sin(np.outer(t, np.linspace(0.5, 1.5, 7)))
    Q = np.column_stack([0.4 * t, 0.3 * np.sin(t), 0.2 * t, q_a])
    ee = mm.fk(Q)[:, :3, 3]
    return {"t": t, "q": Q, "ee_position": ee, "desired_position": ee + 0.01}


def test_page_is_one_file_that_loads_nothing(tmp_path):
    mm = mobman.MobileManipulator.lwa3_rmp400()
    page = viewer.replay(mm, _mm_log(mm, 40.0), tmp_path / "replay.html")
    text = page.read_text()
    assert not re.search(r"<(script|link|img|iframe)[^>]*\b(src|href)\s*=", text, re.I)
    assert "fetch(" not in text.split("</script>", 1)[1]  # the page's own script loads nothing
    # 40 s at 30 frames/s: 1201 frames; the page stays small beside the 0.85 MB viewer.
    view = json.loads(re.search(r"const VIEW = (\{.*?\});", text).group(1))
    assert view["frames"] == 1201 and view["duration"] == pytest.approx(40.0)
    assert page.stat().st_size - len(viewer.page.viewer_bundle()) < 1_000_000


@pytest.mark.parametrize("change, error, match", [
    (lambda log: log.pop("t"), ValueError, r"missing 't'"),
    (lambda log: log.update(t=log["t"][::-1]), ValueError, r"log\['t'\]: expected increasing"),
    (lambda log: log.update(q=log["q"][:, :7]), ValueError, r"log\['q'\]: expected shape \(4001, 10\)"),
    (lambda log: log.update(ee_position=log["ee_position"][:-1]), ValueError, r"log\['ee_position'\]"),
    (lambda log: log["q"].__setitem__((3, 4), np.nan), ValueError, r"log\['q'\]: has non-finite"),
    (lambda log: log.update(q="abc"), TypeError, r"log\['q'\]: expected an array of numbers"),
])
def test_bad_logs_are_refused_naming_the_channel(tmp_path, change, error, match):
    mm = mobman.MobileManipulator.lwa3_rmp400()
    log = _mm_log(mm)
    change(log)
    with pytest.raises(error, match=match):
        viewer.replay(mm, log, tmp_path / "replay.html")
    assert not (tmp_path / "replay.html").exists()


def test_bad_model_fps_and_state_are_refused(tmp_path, lwa3):
    log = {"t": np.arange(3.0), "q": np.zeros((3, 7))}
    with pytest.raises(TypeError, match="model: expected a mobman.Arm"):
        viewer.replay("lwa3", log, tmp_path / "r.html")
    for fps in (0, -1.0, float("nan"), True):
        with pytest.raises(ValueError, match="fps: must be a finite number > 0"):
            viewer.replay(lwa3, log, tmp_path / "r.html", fps=fps)
    with pytest.raises(ValueError, match=r"log\['q'\]: expected shape \(1, 7\)"):
        viewer.show(lwa3, np.zeros(6), tmp_path / "s.html")
    with pytest.raises(ValueError, match="q: expected one configuration"):
        viewer.show(lwa3, np.zeros((2, 7)), tmp_path / "s.html")
    assert viewer.show(lwa3, np.zeros(7), tmp_path / "s.html").stat().st_size > 800_000


def test_a_simulated_scenario_writes_its_replay(tmp_path):
    cfg = tmp_path / "short.toml"
    cfg.write_text("duration = 1.0\nsettle_time = 0.5\n")
    scenarios.run("arm-hold", config=cfg, out=tmp_path)
    page = tmp_path / "arm-hold" / "replay.html"
    metrics = json.loads((tmp_path / "arm-hold" / "metrics.json").read_text())
    assert metrics["replay_bytes"] == page.stat().st_size
    view = json.loads(re.search(r"const VIEW = (\{.*?\});", page.read_text()).group(1))
    assert view["frames"] == 31  # 1 s at 30 frames/s, both ends


def test_cli_replay_prints_the_page_or_refuses(tmp_path, capsys, monkeypatch):
    page = viewer.show(mobman.SkidSteer.rmp400(), [0.0, 0.0, 0.3], tmp_path / "replay.html")
    monkeypatch.setenv("BROWSER", "true")  # a "browser" that opens nothing
    assert cli.main(["replay", str(tmp_path)]) == 0
    assert capsys.readouterr().out.strip() == f"opened: {page.resolve()}"
    assert cli.main(["replay", str(tmp_path), "--print"]) == 0
    assert capsys.readouterr().out.strip() == f"replay: {page.resolve()}"
    assert cli.main(["replay", str(tmp_path / "nothing")]) == 2
    assert "no replay.html" in capsys.readouterr().err


def test_quaternions_are_meshcats_and_take_the_short_way():
    import meshcat.transformations as tf

    rng = np.random.default_rng(3)
    q = rng.normal(size=(500, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    R = np.array([tf.quaternion_matrix(x)[:3, :3] for x in q])
    out = viewer.page._quaternions(R)
    expected = q[:, [1, 2, 3, 0]]  # meshcat's [w, x, y, z] as three.js's [x, y, z, w]
    np.testing.assert_allclose(np.abs(np.sum(out * expected, axis=1)), 1.0, atol=1e-12)
    assert np.all(np.sum(out[1:] * out[:-1], axis=1) >= 0)


def test_static_figures_draw_the_same_scene(lwa3):
    """plots.draw_robot's polygons are the page's shapes at the same pose: the flange marker (the
    sphere of the gripper) is centred on the FK's flange."""
    import matplotlib.pyplot as plt

    from mobman import plots

    q = np.array([0.3, 0.6, -0.2, 1.1, 0.4, 0.9, -0.5])
    ax = plt.figure().add_subplot(projection="3d")
    points = plots.draw_robot(ax, lwa3, q)
    plt.close("all")
    marker = next(s for s in Figure(lwa3).drawing.nodes[Figure(lwa3).flange] if s.kind == "sphere")
    ball = scene.surface(marker, lwa3.fk(q))
    assert np.concatenate(ball).mean(axis=0) == pytest.approx(lwa3.fk(q)[:3, 3], abs=1e-3)
    assert np.all(np.isin(np.round(np.concatenate(ball), 12), np.round(points, 12)))
