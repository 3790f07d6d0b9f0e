"""The type stubs of mobman._core (mobman/_core/*.pyi beside the installed extension), which the build writes
with pybind11-stubgen (CMakeLists.txt): present for every submodule, the same as a generation from the module
now, and valid for a type checker, so that editors complete and type-check the API that exists."""
import subprocess
import sys
from pathlib import Path

import mobman._core

STUBS = Path(mobman._core.__file__).parent / "_core"
SUBMODULES = ["control", "experiments", "options", "plants", "references", "sim"]


def test_stubs_are_installed_for_every_submodule():
    names = {p.stem for p in STUBS.glob("*.pyi")}
    assert names == {"__init__", *SUBMODULES}
    init = (STUBS / "__init__.pyi").read_text()
    assert "class Arm:" in init and "class SkidSteer:" in init
    assert "def run(plant" in (STUBS / "sim.pyi").read_text()
    assert "class BaseTrackingOptions:" in (STUBS / "experiments.pyi").read_text()


def test_stubs_are_those_of_the_module(tmp_path):
    subprocess.run([sys.executable, "-m", "pybind11_stubgen", "mobman._core", "-o", str(tmp_path)], check=True,
                   capture_output=True, text=True)
    for generated in sorted((tmp_path / "mobman" / "_core").glob("*.pyi")):
        assert (STUBS / generated.name).read_text() == generated.read_text(), generated.name


def _mypy(tmp_path: Path, code: str) -> subprocess.CompletedProcess:
    (tmp_path / "snippet.py").write_text(code)
    return subprocess.run([sys.executable, "-m", "mypy", "--no-error-summary", "snippet.py"], cwd=tmp_path,
                          capture_output=True, text=True)


def test_a_type_checker_reads_the_api(tmp_path):
    good = ("import mobman\nfrom mobman import control, sim\n"
            "loop = sim.LoopSettings.for_duration(1.0, 1e-3)\nsteps: int = loop.steps + 1\n"
            "gains = control.KinematicTrackingGains(k_x=2.0, k_y=50.0, k_theta=10.0)\nk: float = gains.k_x\n"
            "arm = mobman.Arm.lwa3()\n")
    result = _mypy(tmp_path, good)
    assert result.returncode == 0, result.stdout + result.stderr
    bad = "from mobman import sim\nloop = sim.LoopSettings.for_duration(1.0, 1e-3)\nname: str = loop.steps\n"
    result = _mypy(tmp_path, bad)
    assert result.returncode == 1 and 'Incompatible types in assignment (expression has type "int"' in result.stdout
