"""make mutate: the mutation suite (docs/testing.md). Applies each mutant of
mutants.toml alone, runs the tests that should notice it, and reports which
mutants were killed (some test failed) and which survived.

A C++ mutant edits a file of cpp/ and is run against an incremental build of
build/cpp (cmake --build, then the GoogleTest binary, optionally filtered); a Python
mutant edits a module of python/mobman in the installed package (.venv's
site-packages: the copy the tests import, which must equal the source) and
runs the pytest files it names. Every file is restored afterwards, also on
an interruption (SIGINT or SIGTERM). Do not commit while it runs: the
working tree holds a mutant. Usage:
    python tests/mutation/run.py [--only ID ...] [--build build/cpp] [--report FILE]
"""
import argparse
import json
import os
import re
import signal
import subprocess
import sys
import sysconfig
import time
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
MUTANTS = Path(__file__).with_name("mutants.toml")


def load(path: Path = MUTANTS) -> list[dict]:
    """The mutants, each checked: a unique id, its keys, a change."""
    mutants = tomllib.loads(path.read_text())["mutant"]
    seen = set()
    for m in mutants:
        for key in ("id", "file", "match", "replace", "why"):
            if key not in m:
                raise SystemExit(f"{path}: mutant {m.get('id', '?')}: missing {key}")
        if m["id"] in seen:
            raise SystemExit(f"{path}: mutant {m['id']}: duplicate id")
        seen.add(m["id"])
        if m["match"] == m["replace"]:
            raise SystemExit(f"{path}: mutant {m['id']}: replace equals match")
    return mutants


def check_matches(mutants: list[dict]) -> None:
    """Each mutant's text occurs exactly once in its file (checked before any is applied)."""
    for m in mutants:
        count = (ROOT / m["file"]).read_text().count(m["match"])
        if count != 1:
            raise SystemExit(f"{MUTANTS}: mutant {m['id']}: the match occurs {count} times in {m['file']} (must be once)")


def target_file(m: dict) -> Path:
    """The file the mutant edits: the source for C++, the installed module for Python."""
    if m["file"].startswith("python/mobman/"):
        installed = Path(sysconfig.get_paths()["purelib"]) / m["file"].removeprefix("python/")
        if installed.read_text() != (ROOT / m["file"]).read_text():
            raise SystemExit(f"{installed} differs from {m['file']}: reinstall the package first (make install)")
        return installed
    return ROOT / m["file"]


def forget_bytecode(module: Path) -> None:
    """Drops module's cached bytecode: a mutant and its restoration can share a size and an mtime second."""
    for pyc in module.parent.glob(f"__pycache__/{module.stem}.*.pyc"):
        pyc.unlink()


def run(cmd: list[str], log) -> int:
    """cmd's exit status; on an interruption its whole process group is ended first, so that no
    compiler writes a mutant's object file after the source has been restored."""
    log.write(f"$ {' '.join(cmd)}\n")
    log.flush()
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        return proc.wait()
    except BaseException:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
        raise


def gtest_failures(text: str) -> list[str]:
    """The names of the failed tests in a GoogleTest output ("[  FAILED  ] Suite.Name (3 ms)")."""
    return sorted(set(re.findall(r"^\[  FAILED  \] (\w+\.\w+)", text, flags=re.M)))


def try_mutant(m: dict, build: Path, log_dir: Path) -> dict:
    target = target_file(m)
    original = target.read_text()
    log_path = log_dir / f"{m['id']}.log"
    start = time.monotonic()
    result = {"id": m["id"], "file": m["file"], "why": m["why"]}
    try:
        target.write_text(original.replace(m["match"], m["replace"], 1))
        forget_bytecode(target)
        with log_path.open("w") as log:
            if m["file"].startswith("cpp/"):
                if run(["cmake", "--build", str(build), "-j", "2", "--target", "mobman_tests"], log) != 0:
                    result["outcome"] = "killed"  # a mutant that does not compile
                    result["by"] = ["(compilation)"]
                    return result
                cmd = [str(build / "tests" / "cpp" / "mobman_tests"), "--gtest_brief=1"]
                if "gtest_filter" in m:
                    cmd.append(f"--gtest_filter={m['gtest_filter']}")
                failed = run(cmd, log) != 0
            else:
                failed = run([sys.executable, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider", *m["pytest"]],
                             log) != 0
        text = log_path.read_text()
        result["outcome"] = "killed" if failed else "survived"
        result["by"] = gtest_failures(text) or [line.split()[1] for line in text.splitlines()
                                                if line.startswith("FAILED ")]
    finally:
        target.write_text(original)
        forget_bytecode(target)
        result["seconds"] = round(time.monotonic() - start, 1)
    return result


def _interrupt(signum, frame):
    raise KeyboardInterrupt(f"signal {signum}")


def main(argv=None) -> int:
    # A background job inherits SIGINT ignored: both signals restore the file at hand.
    signal.signal(signal.SIGINT, _interrupt)
    signal.signal(signal.SIGTERM, _interrupt)
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", nargs="*", help="mutant ids to run, in this order (default: all, in the file's order)")
    ap.add_argument("--build", default="build/cpp")
    ap.add_argument("--report", default="build/mutation/report.json")
    args = ap.parse_args(argv)
    mutants = load()
    if args.only:
        unknown = set(args.only) - {m["id"] for m in mutants}
        if unknown:
            raise SystemExit(f"unknown mutant ids: {sorted(unknown)}")
        by_id = {m["id"]: m for m in mutants}
        mutants = [by_id[i] for i in args.only]  # in the order given
    check_matches(mutants)
    report = ROOT / args.report
    log_dir = report.parent / "logs"
    log_dir.mkdir(parents=True, exist_ok=True)
    results = []
    for m in mutants:
        r = try_mutant(m, ROOT / args.build, log_dir)
        results.append(r)
        print(f"{r['outcome']:9} {r['id']:40} {r['seconds']:7.1f} s  {', '.join(r['by'][:3])}", flush=True)
        report.write_text(json.dumps(results, indent=1))
    # The build follows the restored sources again.
    if any(m["file"].startswith("cpp/") for m in mutants):
        subprocess.run(["cmake", "--build", args.build, "-j", "2", "--target", "mobman_tests"], cwd=ROOT,
                       stdout=subprocess.DEVNULL)
    killed = sum(r["outcome"] == "killed" for r in results)
    print(f"mutation score: {killed}/{len(results)} killed; survivors: "
          f"{[r['id'] for r in results if r['outcome'] != 'killed']}")
    return 0 if killed == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
