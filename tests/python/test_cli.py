"""Command line: mobman info, run, demo."""
import json
import subprocess
import sys

import pytest

from mobman import cli, scenarios


def test_info_prints_the_model(capsys):
    assert cli.main(["info"]) == 0
    out = capsys.readouterr().out
    for needle in ["DH table", "joint_7", "17.913 kg", "stretched reach 1.2902 m", "370.0"]:
        assert needle in out


def test_run_kinematics_writes_metrics(tmp_path):
    assert cli.main(["run", "kinematics", "--out", str(tmp_path)]) == 0
    m = json.loads((tmp_path / "kinematics" / "metrics.json").read_text())
    assert m["flange_at_zero_m"] == pytest.approx([0, 0, 1.2902], abs=1e-12)
    assert m["jacobian_fd_max_error"] < 1e-8
    assert (tmp_path / "kinematics" / "workspace.png").stat().st_size > 10_000


def test_bad_config_is_refused_with_the_key(tmp_path, capsys):
    cfg = tmp_path / "c.toml"
    cfg.write_text("sampels = 3\n")
    assert cli.main(["run", "kinematics", "--config", str(cfg), "--out", str(tmp_path)]) == 2
    assert "unknown key 'sampels'" in capsys.readouterr().err
    cfg.write_text('samples = "many"\n')
    assert cli.main(["run", "kinematics", "--config", str(cfg), "--out", str(tmp_path)]) == 2
    assert "'samples' must be int" in capsys.readouterr().err
    cfg.write_text("samples = [\n")
    assert cli.main(["run", "kinematics", "--config", str(cfg), "--out", str(tmp_path)]) == 2
    assert "not valid TOML" in capsys.readouterr().err


def _strict_json(path):
    """The file parsed as strict JSON: NaN and Infinity are refused (a never-reached time is null)."""
    def refuse(constant):
        raise ValueError(f"{path}: {constant} is not JSON")
    return json.loads(path.read_text(), parse_constant=refuse)


def test_demo_runs_every_scenario(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "mobman.cli", "demo", "--out", str(tmp_path)],
                          capture_output=True, text=True, check=True)
    combined = _strict_json(tmp_path / "metrics.json")
    for name in scenarios.names():
        runs = [key for key in combined if key == name or key.startswith(name + "-")]
        assert runs, name
        for key in runs:  # one directory per scenario (and mode)
            assert key in proc.stdout
            assert _strict_json(tmp_path / key / "metrics.json") == combined[key]
