"""A short smoke of each fuzz harness (fuzz/, docs/fuzzing.md): a few thousand
executions from the shipped seeds, with a fixed seed so that it is the same
run every time; `make fuzz` runs them for minutes. A finding (a disallowed
exception, a non-finite result, a crash or a hang) makes the harness exit
non-zero and names its input file."""
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("atheris")

ROOT = Path(__file__).resolve().parents[2]
RUNS = 2000


@pytest.mark.parametrize("harness", ["urdf", "toml_config", "arrays"])
def test_fuzz_smoke(harness, tmp_path):
    env = {**os.environ, "MOBMAN_FUZZ_DIR": str(tmp_path)}
    env.pop("MOBMAN_FUZZ_KNOWN", None)
    r = subprocess.run([sys.executable, str(ROOT / "fuzz" / "run.py"), harness, f"-runs={RUNS}", "-seed=1",
                        "-timeout=10"], env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    # libFuzzer can report more runs than -runs asks for (it counts the seed inputs it reads first).
    done = re.search(r"^Done (\d+) runs", r.stderr, flags=re.M)
    assert done and int(done.group(1)) >= RUNS, r.stderr[-3000:]
