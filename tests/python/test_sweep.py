"""mobman sweep (docs/sweeps.md): reproducible samples on every executor, no sample lost to a killed Dask worker
or an interrupted run, failed samples recorded, bad studies refused before any sample runs. Tiny studies of
short runs: seconds."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from mobman import cli, plots, sweep
from mobman.sweep.samples import tasks

# The consistent-mode MRAC with a payload, 4 s at 1 kHz (~0.1 s a sample), adaptive and nominal (a grid).
TINY = """
scenario = "mrac"
mode = "consistent-payload"
samples = {samples}
seed = 12345
[set]
"consistent.duration" = 4.0
[parameters]
"plant.mass" = {{ distribution = "uniform", low = 130.0, high = 170.0 }}
"payload.time" = {{ distribution = "uniform", low = 1.0, high = 2.0 }}
"consistent.friction_scale" = {{ distribution = "log-uniform", low = 0.8, high = 1.25 }}
"consistent.estimator.dead_zone" = {{ distribution = "grid", values = [0.0, 1e300], labels = ["adaptive", "nominal"] }}
[thresholds]
"rms_tracking_error.y" = {{ max = 0.1 }}
[report]
envelope = {{ parameter = "plant.mass", metric = "rms_tracking_error.y", series = "consistent.estimator.dead_zone" }}
"""


def _study(tmp_path: Path, text: str = TINY, name: str = "tiny", **fields) -> Path:
    path = tmp_path / f"{name}.toml"
    path.write_text(text.format(**{"samples": 4, **fields}))
    return path


def _reproducible(table) -> dict:
    """The table's columns without its measured times (wall clock: differs from run to run); nan as "nan", so
    that equal tables compare equal."""
    return {c: ["nan" if isinstance(v, float) and np.isnan(v) else v for v in table.column(c).to_pylist()]
            for c in table.column_names if not sweep.is_timing(c)}


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("serial")
    return sweep.run(_study(tmp), tmp / "out", executor="serial")


def test_serial_run_writes_every_sample_its_summary_and_figures(serial, tmp_path):
    table = serial.table
    assert table.num_rows == 8 == serial.study.runs
    assert table.column("sample_id").to_pylist() == list(range(8))
    assert set(table.column("grid_point").to_pylist()) == {"adaptive", "nominal"}
    assert table.column("status").to_pylist() == ["ok"] * 8
    # The run's warnings are kept with its row (4 s: the window 10 s after the payload is empty), not printed.
    assert all("Mean of empty slice" in w for w in table.column("warnings").to_pylist())
    # A row is the sample's metrics.json row (without its times) with its parameters.
    metrics = json.loads(table.column("metrics_json")[0].as_py())
    assert metrics["rms_tracking_error"]["y"] == table.column("metric.rms_tracking_error.y")[0].as_py()
    assert "wall_time_s" not in metrics
    # The nominal controller does not adapt (a dead zone no error reaches): its mass estimate stays at the prior's.
    nominal = np.array(table.column("grid_point").to_pylist()) == "nominal"
    m_hat = table.column("metric.m_hat_final").to_numpy()
    assert np.all(m_hat[nominal] == 175.0) and np.all(m_hat[~nominal] != 175.0)
    # The pass/fail column is the threshold applied to the metric.
    y = table.column("metric.rms_tracking_error.y").to_numpy()
    assert table.column("passed").to_pylist() == (y <= 0.1).tolist()
    out = Path(serial.figures[0]).parent
    assert _reproducible(pq.read_table(out / "samples.parquet")) == _reproducible(table)
    assert {p.name for p in serial.figures} == {"histograms.png", "scatter.png", "envelope.png"}
    assert all(p.stat().st_size > 10_000 for p in serial.figures)
    assert "rms_tracking_error.y <= 0.1" in serial.summary and "worst samples" in (out / "summary.txt").read_text()


def test_pool_and_local_cluster_give_the_serial_table(serial, tmp_path):
    path = Path(serial.study.name)  # the same study file, loaded again
    study = _study(tmp_path)
    expected = _reproducible(serial.table)
    for kind, workers in (("local", 2), ("local", 1), ("dask-local", 2)):
        out = sweep.run(study, tmp_path / f"{kind}-{workers}", executor=kind, workers=workers, figures_too=False)
        assert _reproducible(out.table) == expected, (kind, workers, path)


def test_a_sample_does_not_depend_on_the_number_of_samples(tmp_path):
    few, more = (tasks(sweep.load(_study(tmp_path, samples=n, name=f"s{n}"))) for n in (3, 5))
    assert [t.values for t in few] == [t.values for t in more[:len(few)]]
    assert len({json.dumps(t.values, sort_keys=True) for t in more}) == len(more)


def test_a_killed_dask_worker_loses_no_sample(serial, tmp_path):
    from distributed import Client, LocalCluster

    killed = []
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        pids = client.run(os.getpid)

        def kill_one(row):
            if not killed:  # after the first row: the other samples are queued or running on both workers
                pid = next(iter(pids.values()))
                os.kill(pid, signal.SIGKILL)
                killed.append(pid)
        out = sweep.run(_study(tmp_path, samples=8), tmp_path / "out", scheduler=cluster.scheduler_address,
                        on_row=kill_one, figures_too=False)
        assert killed and killed[0] not in client.run(os.getpid).values()
    ids = out.table.column("sample_id").to_pylist()
    assert ids == list(range(16)) and len(set(ids)) == 16
    assert out.table.column("status").to_pylist() == ["ok"] * 16
    serial_16 = sweep.run(_study(tmp_path, samples=8), tmp_path / "serial", executor="serial", figures_too=False)
    assert _reproducible(out.table) == _reproducible(serial_16.table)


def test_an_interrupted_study_resumes_to_the_uninterrupted_table(tmp_path):
    # 200 samples of ~10-40 ms: the run lasts seconds after its second part (a part per 0.5 s), so the kill
    # lands mid-run on a fast machine too (40 samples once finished between two polls).
    draws = 100
    total = 2 * draws
    study = _study(tmp_path, samples=draws)
    out = tmp_path / "out"
    command = [sys.executable, "-m", "mobman.cli", "sweep", str(study), "--workers", "1", "--out", str(out), "--quiet"]
    # Its own process group, killed whole: the pool's workers die with the run (killed alone, they were left
    # behind idle, ~100 MB each, one set per run of the suite).
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    deadline = time.monotonic() + 120
    while not len(list((out / "parts").glob("part-*.parquet"))) >= 2 and time.monotonic() < deadline:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert not (out / "samples.parquet").exists(), "the run finished before it was killed: nothing tested"
    written = sum(pq.read_table(p).num_rows for p in (out / "parts").glob("part-*.parquet"))
    assert 0 < written < total
    resumed = subprocess.run(command, capture_output=True, text=True, check=True)
    assert f"{total - written} samples run" in resumed.stdout
    expected = sweep.run(study, tmp_path / "uninterrupted", executor="local", workers=2, figures_too=False)
    table = pq.read_table(out / "samples.parquet")
    assert _reproducible(table) == _reproducible(expected.table)
    assert not list((out / "parts").glob("*"))  # folded into samples.parquet


def test_a_failing_sample_is_recorded_with_its_error(tmp_path):
    # Masses below 0 are refused by the plant's options: those samples fail, the others run.
    study = _study(tmp_path, TINY.replace("low = 130.0, high = 170.0", "low = -100.0, high = 300.0"), samples=6)
    out = sweep.run(study, tmp_path / "out", executor="serial", figures_too=False)
    table = out.table
    mass = table.column("param.plant.mass").to_numpy()
    status = np.array(table.column("status").to_pylist())
    assert table.num_rows == 12 and (mass <= 0).any() and (mass > 0).any()
    assert np.all((status == "failed") == (mass <= 0))
    errors = [e for e in table.column("error").to_pylist() if e]
    assert errors and all("plant.mass" in e for e in errors)
    assert not any(np.array(table.column("passed").to_pylist())[status == "failed"])
    assert np.all(np.isnan(table.column("metric.m_hat_final").to_numpy()[status == "failed"]))
    assert f"failed runs (raised or diverged): {int((status == 'failed').sum())} of 12" in out.summary


@pytest.mark.parametrize("change, needles", [
    (('"plant.mass" =', '"plant.mas" ='), ["plant.mas", "unknown configuration key"]),
    (('"plant.mass" =', '"plant.mass.x" ='), ["plant.mass.x"]),
    (("low = 130.0, high = 170.0", "low = 170.0, high = 130.0"), ["plant.mass", "low must be < high"]),
    (('{ distribution = "uniform", low = 1.0, high = 2.0 }', '{ distribution = "normal", mean = 1.5, std = -0.1 }'),
     ["payload.time", "std", "> 0"]),
    (('"log-uniform", low = 0.8', '"log-uniform", low = 0.0'), ["consistent.friction_scale", "low", "> 0"]),
    (('distribution = "uniform", low = 1.0', 'distribution = "uniform", lo = 1.0'), ["payload.time", "lo"]),
    (('distribution = "uniform", low = 1.0', 'distribution = "gamma", low = 1.0'), ["payload.time", "distribution"]),
    (('"rms_tracking_error.y" = {', '"rms_tracking_error.z" = {'), ["rms_tracking_error.z", "writes no metric"]),
    (('metric = "rms_tracking_error.y"', 'metric = "peak_error"'), ["peak_error", "writes no metric"]),
    (('"consistent.duration" = 4.0', '"consistent.duration" = "long"'), ["consistent.duration", "must be float"]),
    (('"consistent.duration" = 4.0', '"consistent.duration" = 4.0\n"consistent.initial_pose[3]" = 1.0'),
     ["consistent.initial_pose", "no entry 3"]),
    (('"plant.mass" =', '"variant.slalom" ='), ["variant.slalom", "gives numbers"]),
    (('"plant.mass" = {{ distribution = "uniform", low = 130.0, high = 170.0 }}',
      '"consistent.controller.measured_lateral_velocity" = {{ distribution = "choice", values = [1.5] }}'),
     ["consistent.controller.measured_lateral_velocity", "must be bool"]),
    (("samples = {samples}", "samples = -3"), ["samples", ">= 1"]),
    (('scenario = "mrac"', 'scenario = "mrac"\nscenery = 1'), ["scenery"]),
    (('[set]', '[set\n'), ["not valid TOML"]),
])
def test_a_bad_study_is_refused_before_any_sample_runs(tmp_path, capsys, change, needles):
    study = _study(tmp_path, TINY.replace(*change))
    code = cli.main(["sweep", str(study), "--out", str(tmp_path / "out"), "--quiet"])
    err = capsys.readouterr().err
    assert code == 2 and err.startswith("mobman: error: ") and err.count("\n") == 1, err
    assert all(n in err for n in needles), err
    assert not (tmp_path / "out" / "parts").exists()


def test_bad_command_line_values_are_refused(tmp_path, capsys):
    study = _study(tmp_path)
    for args, needle in ((["--samples", "0"], "--samples"), (["--workers", "0"], "--workers"),
                         (["--scheduler", "127.0.0.1"], "--scheduler"),
                         (["--scheduler", "tcp://h:1", "--cluster", "local"], "not allowed with")):
        try:
            code = cli.main(["sweep", str(study), "--out", str(tmp_path / "o"), "--quiet", *args])
        except SystemExit as e:  # argparse's own refusals
            code = e.code
        err = capsys.readouterr().err
        assert code == 2 and err.startswith("mobman: error: ") and needle in err, err
    assert not (tmp_path / "o" / "parts").exists()


def test_another_study_in_the_same_directory_is_refused(serial, tmp_path):
    out = Path(serial.figures[0]).parent
    other = _study(tmp_path, TINY.replace("seed = 12345", "seed = 54321"))
    with pytest.raises(ValueError, match="another study.*seed"):
        sweep.run(other, out, executor="serial")


def test_the_shipped_studies_load(tmp_path):
    assert {"mrac-robustness", "arm-mismatch"} <= set(sweep.shipped())
    for name in sweep.shipped():
        study = sweep.load(name)
        assert 10 <= study.samples <= 100 and study.thresholds and study.envelope, name


def test_plots_draw_nothing_when_disabled(tmp_path):
    log = {"reference_pose": np.zeros((3, 3)), "pose": np.zeros((3, 3))}
    with plots.disabled():
        assert plots.mrac_trajectory(log, tmp_path / "a.png") is None
    assert not (tmp_path / "a.png").exists()
    assert plots.mrac_trajectory(log, tmp_path / "a.png") == tmp_path / "a.png" and (tmp_path / "a.png").exists()


def test_the_example_of_docs_sweeps_is_a_valid_study(tmp_path):
    text = (Path(__file__).resolve().parents[2] / "docs" / "sweeps.md").read_text()
    block = text.split("```toml\n", 1)[1].split("```", 1)[0]
    study = sweep.load(_study(tmp_path, block.replace("{", "{{").replace("}", "}}"), name="docs"))
    assert len(study.parameters) == 7 and len(study.grid_points) == 2 and study.envelope


def test_each_draw_has_its_own_noise_seed():
    study = sweep.load("arm-mismatch", 6)
    runs = tasks(study)
    seeds = [t.values["noise.seed"] for t in runs]
    assert len(set(seeds)) == 6 and all(0 <= s <= 2**31 - 1 for s in seeds)
    assert [t.overrides["noise"]["seed"] for t in runs] == seeds
    # A list key given one number: every joint's noise.
    assert all(t.overrides["noise"]["position_std"] == [t.values["noise.position_std"]] * 7 for t in runs)


def test_a_choice_of_lists_is_a_json_column_and_an_envelope_series(tmp_path):
    text = TINY.replace('"consistent.estimator.dead_zone" = {{ distribution = "grid", values = [0.0, 1e300], '
                        'labels = ["adaptive", "nominal"] }}',
                        '"consistent.estimator.gamma" = {{ distribution = "choice", values = [[20.0, 50.0], [5.0, 5.0]], '
                        'labels = ["fast", "slow"] }}').replace("consistent.estimator.dead_zone", "consistent.estimator.gamma")
    out = sweep.run(_study(tmp_path, text, samples=6), tmp_path / "out", executor="serial")
    gammas = out.table.column("param.consistent.estimator.gamma").to_pylist()
    assert set(gammas) <= {"[20.0, 50.0]", "[5.0, 5.0]"} and len(gammas) == 6
    assert (tmp_path / "out" / "envelope.png").stat().st_size > 10_000
