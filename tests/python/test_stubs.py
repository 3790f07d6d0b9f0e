"""The type stubs of mobman._core (mobman/_core/*.pyi beside the installed extension), which the build writes
with pybind11-stubgen (CMakeLists.txt): present for every submodule, the same as a generation from the module
now, and valid for a type checker, so that editors complete and type-check the API that exists."""
import subprocess
import sys
from pathlib import Path

from mypy import api as mypy

import mobman._core

STUBS = Path(mobman._core.__file__).parent / "_core"
SUBMODULES = ["control", "experiments", "plants", "references", "sim"]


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


def test_stubs_type_check():
    out, err, status = mypy.run([str(STUBS), "--no-error-summary"])
    assert status == 0, out + err
