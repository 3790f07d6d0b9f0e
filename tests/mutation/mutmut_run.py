"""make mutate's Python part: mutmut (https://github.com/boxed/mutmut) over the modules that
tests/mutation/mutmut.toml lists. mutmut imports the package from the root of its copy and names mutants by
their path from there, so python/mobman is staged as build/mutmut/mobman with the compiled _core of the
installed package beside it (it exists only there), and tests/python as build/mutmut/tests/python. The
counts by status go to build/mutation/mutmut.json, every mutant not killed is printed (mutmut show NAME in
build/mutmut gives its diff). Usage: python tests/mutation/mutmut_run.py"""
import json
import shutil
import subprocess
import sys
import sysconfig
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
STAGE = ROOT / "build" / "mutmut"
REPORT = ROOT / "build" / "mutation" / "mutmut.json"


def stage() -> None:
    installed = Path(sysconfig.get_paths()["platlib"]) / "mobman"
    shutil.rmtree(STAGE, ignore_errors=True)
    ignore = shutil.ignore_patterns("__pycache__")
    shutil.copytree(ROOT / "python" / "mobman", STAGE / "mobman", ignore=ignore)
    for compiled in [*installed.glob("_core*.so"), installed / "_core"]:
        (shutil.copytree if compiled.is_dir() else shutil.copy2)(compiled, STAGE / "mobman" / compiled.name)
    shutil.copytree(ROOT / "tests" / "python", STAGE / "tests" / "python", ignore=ignore)
    shutil.copy2(Path(__file__).with_name("mutmut.toml"), STAGE / "pyproject.toml")


def mutmut(*args: str, capture: bool = False) -> str:
    run = subprocess.run([sys.executable, "-m", "mutmut", *args], cwd=STAGE, text=True,
                         capture_output=capture, check=not capture)
    return run.stdout


def main() -> int:
    stage()
    mutmut("run")
    statuses = {}
    for line in mutmut("results", "--all", "true", capture=True).splitlines():
        name, sep, status = line.strip().rpartition(": ")
        if sep:
            statuses[name] = status
    counts = Counter(statuses.values())
    REPORT.parent.mkdir(parents=True, exist_ok=True)
    REPORT.write_text(json.dumps({"counts": counts, "not_killed": {k: v for k, v in statuses.items()
                                                                   if v != "killed"}}, indent=2) + "\n")
    tried = sum(n for s, n in counts.items() if s != "no tests")
    print(f"mutmut: {len(statuses)} mutants, {counts.get('killed', 0)} killed of {tried} with tests "
          f"({dict(counts)}); report {REPORT.relative_to(ROOT)}")
    for name, status in statuses.items():
        if status != "killed":
            print(f"  {status:10} {name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
