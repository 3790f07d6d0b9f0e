"""Command line: mobman info, run, demo."""
import json
import os
import resource
import shutil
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
            # a simulated run: its 3-D replay beside its figures (one wheel on a road has no robot to draw)
            if combined[key].get("sim_time_s") and key not in ("traction-single-wheel", "traction-mu-step"):
                assert (tmp_path / key / "replay.html").stat().st_size == combined[key]["replay_bytes"], key
    for study in cli.DEMO_STUDIES:  # and the shipped robustness studies (docs/sweeps.md)
        assert f"sweep {study}:" in proc.stdout and f"study {study}:" in proc.stdout
        assert (tmp_path / f"sweep-{study}" / "samples.parquet").exists()


# ---- every expected failure of the installed command: one line on stderr, exit status 2, no traceback

def _mobman(*args, cwd=None, **kwargs) -> subprocess.CompletedProcess:
    exe = shutil.which("mobman", path=os.path.dirname(sys.executable)) or shutil.which("mobman")
    assert exe, "the mobman command is not installed"
    return subprocess.run([exe, *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=300, **kwargs)


def _refused(proc: subprocess.CompletedProcess, *needles: str) -> str:
    """The one error line of a refused command (checks the exit status and that nothing else was written)."""
    assert proc.returncode == 2, (proc.returncode, proc.stderr)
    assert "Traceback" not in proc.stderr
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and proc.stderr.endswith("\n"), proc.stderr
    assert lines[0].startswith("mobman: error: "), lines[0]
    for needle in needles:
        assert needle in lines[0], (needle, lines[0])
    return lines[0]


@pytest.fixture
def files(tmp_path):
    """Bad inputs: a plain file, a non-UTF-8 TOML, a malformed TOML, a URDF that is not XML."""
    (tmp_path / "plain").write_text("not a directory\n")
    (tmp_path / "latin1.toml").write_bytes(b"# caf\xe9\nsamples = 20\n")
    (tmp_path / "broken.toml").write_text("samples = [\n")
    (tmp_path / "broken.urdf").write_text("<robot name='x'><link name=")
    (tmp_path / "latin1.urdf").write_bytes(b"<robot name='caf\xe9'><link name='base_link'/></robot>")
    return tmp_path


def test_out_that_is_a_file_or_under_a_file(files):
    _refused(_mobman("run", "kinematics", "--out", files / "plain"), "--out", "not a directory")
    _refused(_mobman("run", "kinematics", "--out", files / "plain" / "sub"), "--out", "cannot create")
    _refused(_mobman("demo", "--out", files / "plain"), "--out")


def test_out_that_cannot_be_written(files):
    """A read-only output directory (the figures cannot be written): root may write anywhere, so only unprivileged."""
    if os.geteuid() == 0:
        # root ignores permissions: a path in a read-only filesystem instead
        _refused(_mobman("run", "kinematics", "--out", "/proc/mobman-out"), "--out", "/proc/mobman-out")
        return
    out = files / "ro"
    out.mkdir(mode=0o500)
    _refused(_mobman("run", "kinematics", "--out", out), "--out", "not writable")


def test_config_files_that_cannot_be_read(files):
    _refused(_mobman("run", "kinematics", "--config", files / "missing.toml", "--out", files / "o"),
             "cannot read", "missing.toml")
    _refused(_mobman("run", "kinematics", "--config", files, "--out", files / "o"), "cannot read", "directory")
    _refused(_mobman("run", "kinematics", "--config", files / "broken.toml", "--out", files / "o"), "not valid TOML")


def test_config_not_utf8_names_the_byte_offset(files):
    _refused(_mobman("run", "kinematics", "--config", files / "latin1.toml", "--out", files / "o"),
             "latin1.toml", "not UTF-8", "0xe9", "offset 5")


@pytest.mark.parametrize("value, needle", [("inf", "expected an integer"), ("5.5", "expected an integer"),
                                           ("1e300", "expected an integer"), ("3", "must be an integer in [10, "),
                                           ("100000000000000", "out of the range")])
def test_samples_refused_with_the_key(files, value, needle):
    cfg = files / "c.toml"
    cfg.write_text(f"samples = {value}\n")
    line = _refused(_mobman("run", "kinematics", "--config", cfg, "--out", files / "o"), needle)
    assert line.startswith("mobman: error: samples: ")


def test_bad_urdf_paths_and_documents(files):
    base = ("--base-link", "base_link", "--tip-link", "flange")
    _refused(_mobman("info", "--urdf", files / "missing.urdf", *base), "missing.urdf")
    _refused(_mobman("info", "--urdf", files, *base))
    _refused(_mobman("info", "--urdf", files / "broken.urdf", *base))
    _refused(_mobman("info", "--urdf", files / "latin1.urdf", *base))


def test_usage_errors_are_one_line(files):
    _refused(_mobman("run", "no-such-scenario"), "invalid choice")
    _refused(_mobman("run", "mrac", "--mode", "nope", "--out", files / "o"), "--mode must be one of")
    _refused(_mobman("frobnicate"), "invalid choice")


def test_out_of_memory_is_one_line(files):
    """A survey too large for the address space: a MemoryError, reported as one line."""
    cfg = files / "c.toml"
    cfg.write_text("samples = 1000000\n")
    limit = 600_000_000  # the imports fit, the survey's arrays do not

    def cap():
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    _refused(_mobman("run", "kinematics", "--config", cfg, "--out", files / "o", preexec_fn=cap), "out of memory")
