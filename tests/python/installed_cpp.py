"""The C++ package that pip installed with mobman, and programs built against it.

pip unpacks the wheel's data tree into the environment's prefix: under
``make test`` that is .venv (.venv/include/mobman, .venv/lib/libmobman.a,
.venv/lib/cmake/mobman, .venv/share/mobman). The files are found through the
installed distribution's RECORD, so the helpers follow wherever pip put them.
"""
import importlib.metadata
import os
import shutil
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def installed_files() -> list[Path]:
    """Absolute paths of every file pip installed for the mobman distribution."""
    dist = importlib.metadata.distribution("mobman")
    return [Path(os.path.normpath(dist.locate_file(f))) for f in dist.files or ()]


def installed_prefix() -> Path:
    """The prefix that holds the C++ package: the folder of share/mobman/lwa3.urdf."""
    for path in installed_files():
        if path.parts[-3:] == ("share", "mobman", "lwa3.urdf"):
            return path.parents[2]
    raise AssertionError("the installed mobman distribution has no share/mobman/lwa3.urdf "
                         "(its RECORD lists no data files): is it installed by pip?")


def cpp_files(prefix: Path) -> list[Path]:
    """The installed files of the C++ package, relative to prefix: include/,
    share/ and lib*/ except the Python library folder."""
    out = []
    for path in installed_files():
        try:
            rel = path.relative_to(prefix)
        except ValueError:
            continue
        top = rel.parts[0]
        if top in ("include", "share") or (top.startswith("lib") and not rel.parts[1].startswith("python")):
            out.append(rel)
    return out


def copy_cpp_package(prefix: Path, dest: Path) -> None:
    """Copy the C++ package to dest with the same layout, as moving the environment would."""
    for rel in cpp_files(prefix):
        (dest / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(prefix / rel, dest / rel)


def run(cmd, **kwargs) -> str:
    """Run a command; on failure, fail with its output."""
    proc = subprocess.run([str(c) for c in cmd], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, **kwargs)
    assert proc.returncode == 0, f"{' '.join(map(str, cmd))} exited {proc.returncode}:\n{proc.stdout}"
    return proc.stdout


def cmake_build(source: Path, build: Path, prefix: Path, *options: str) -> str:
    """Configure source against prefix the README's way (-DCMAKE_PREFIX_PATH=prefix,
    find_package(mobman)), build it, and return the build's verbose output (with
    the link line)."""
    cmake = shutil.which("cmake")
    assert cmake, "cmake is not on PATH"
    run([cmake, "-S", source, "-B", build, f"-DCMAKE_PREFIX_PATH={prefix}", *options])
    return run([cmake, "--build", build, "--verbose", "--parallel", "1"])


def cache_value(build: Path, name: str) -> str:
    """A CMake cache entry of a configured build folder."""
    for line in (build / "CMakeCache.txt").read_text().splitlines():
        key, sep, value = line.partition("=")
        if sep and key.split(":")[0] == name:
            return value
    raise AssertionError(f"{name} is not in {build}/CMakeCache.txt")
