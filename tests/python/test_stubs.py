"""The type stubs of mobman._core (python/mobman/_core/*.pyi) are what pybind11-stubgen makes of the built
extension: regenerate them and compare, so that editors complete and type-check the API that exists.
After a change to the bindings: `make stubs`."""
import subprocess
import sys
from pathlib import Path

from mypy import api as mypy

ROOT = Path(__file__).resolve().parents[2]
STUBS = ROOT / "python" / "mobman" / "_core"


def _generate(out: Path) -> dict[str, str]:
    subprocess.run([sys.executable, "-m", "pybind11_stubgen", "mobman._core", "-o", str(out)], check=True,
                   capture_output=True, text=True)
    return {p.name: p.read_text() for p in sorted((out / "mobman" / "_core").glob("*.pyi"))}


def test_checked_in_stubs_match_the_extension(tmp_path):
    generated = _generate(tmp_path)
    checked_in = {p.name: p.read_text() for p in sorted(STUBS.glob("*.pyi"))}
    assert set(generated) == set(checked_in), "run `make stubs`"
    for name, text in generated.items():
        assert checked_in[name] == text, f"{name} differs from the extension: run `make stubs`"


def test_stubs_type_check():
    out, err, status = mypy.run([str(STUBS), "--no-error-summary"])
    assert status == 0, out + err
