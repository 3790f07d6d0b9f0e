"""find_package(mobman) against the pip-installed package, the README's C++ path.

The README's path is: pip install the package into .venv, then
``cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=$PWD/.venv``,
build, run. These tests take the package that pip installed for the interpreter
running them, found through the distribution's RECORD (installed_cpp.py).
Under ``make test`` (and so in CI, from a clean clone) that is the wheel
that the Makefile's install target has just built from the checkout and
installed into a .venv with ``pip install ".[test]"`` - the README's
``.venv``, so no second build of the extension (about 5 minutes on 2 cores)
is needed here. The tests:

- run the README's shell commands as written (configure examples/cpp with
  -DCMAKE_PREFIX_PATH=$PWD/.venv, build, run) from a folder whose .venv is
  that prefix, and check that CMake took the package from there;
- check that the installed CMake files name no absolute path of the install
  (nor of the wheel's build folder): every path is computed from the config
  file's own location;
- copy the installed C++ tree (every file of the distribution under
  include/, lib/ and share/, same layout) to another folder, which is what
  moving the venv or installing with ``pip install --user`` / ``--prefix``
  does to it, and build and run the example against the copy alone: CMake
  must find the copy, link the copy's libmobman.a and read the copy's URDF.
  The copy is built with -march=native, so a consumer whose Eigen would
  default to a wider alignment (AVX) links the portable library through
  the EIGEN_MAX_ALIGN_BYTES that mobman::core exports.

``pip install --target DIR`` is not a place for the C++ package: pip moves
the wheel's data tree into DIR except its lib/ (it skips the data items that
overlap the lib/python folder of its temporary home scheme), so
lib/libmobman.a and lib/cmake/mobman never reach DIR. ``pip install --prefix
DIR`` with -DCMAKE_PREFIX_PATH=DIR works (the same layout as a venv).

Cost: three CMake configures and three one-file builds, about half a minute.
"""
import os
import re
import subprocess

import pytest

from installed_cpp import REPO, cache_value, cmake_build, copy_cpp_package, cpp_files, installed_prefix, run

FLANGE_AT_ZERO = re.compile(r"flange at q=0: +0 +0 +1\.2902\b")


def _same(a, b):
    return os.path.realpath(a) == os.path.realpath(b)


@pytest.fixture(scope="module")
def prefix():
    return installed_prefix()


def _cmake_files(root):
    return sorted(root.glob("lib*/cmake/mobman/*.cmake"))


def _run_example(build, urdf):
    out = subprocess.run([build / "lwa3_example", urdf], capture_output=True, text=True, check=True).stdout
    assert FLANGE_AT_ZERO.search(out), out


def test_installed_layout(prefix):
    rel = {p.as_posix() for p in cpp_files(prefix)}
    assert "include/mobman/io/urdf.hpp" in rel
    assert "share/mobman/lwa3.urdf" in rel
    assert any(re.fullmatch(r"lib[^/]*/libmobman\.a", p) for p in rel), sorted(rel)
    assert {p.name for p in _cmake_files(prefix)} >= {"mobmanConfig.cmake", "mobmanConfigVersion.cmake",
                                                      "mobmanTargets.cmake"}


def _readme_shell_block():
    blocks = [b for b in re.findall(r"```sh\n(.*?)```", (REPO / "README.md").read_text(), flags=re.S)
              if "examples/cpp" in b]
    assert len(blocks) == 1, blocks
    return blocks[0]


def test_readme_path(prefix, tmp_path):
    """The README's commands as written, run from a folder whose .venv is the
    environment pip installed into and whose examples/ is the checkout's."""
    (tmp_path / ".venv").symlink_to(prefix, target_is_directory=True)
    (tmp_path / "examples").symlink_to(REPO / "examples", target_is_directory=True)
    out = run(["bash", "-e", "-c", _readme_shell_block()], cwd=tmp_path)
    assert FLANGE_AT_ZERO.search(out), out
    assert _same(cache_value(tmp_path / "build-example", "mobman_DIR"), _cmake_files(prefix)[0].parent)


def test_exported_paths_are_relative(prefix):
    """The installed CMake files compute every path from their own location."""
    files = _cmake_files(prefix)
    text = "\n".join(f.read_text() for f in files)
    for absolute in {str(prefix), os.path.realpath(prefix)}:
        assert absolute not in text
    assert not re.search(r"/wheel/(data|platlib)\b", text)  # scikit-build-core's staging folder
    locations = re.findall(r'IMPORTED_LOCATION\w* "([^"]*)"', text)
    assert locations and all(loc.startswith("${_IMPORT_PREFIX}/") for loc in locations), locations
    # What consumers must share with the library travels with mobman::core.
    assert re.search(r'INTERFACE_COMPILE_DEFINITIONS "[^"]*EIGEN_MAX_ALIGN_BYTES=16', text)
    assert re.search(r'INTERFACE_COMPILE_FEATURES "[^"]*cxx_std_17', text)
    # The static library's private dependency is still on consumers' link line.
    assert "$<LINK_ONLY:urdfdom::urdfdom_model>" in text


def test_moved_package(prefix, tmp_path):
    """The installed C++ tree, copied elsewhere, works from there alone."""
    moved = tmp_path / "elsewhere" / "prefix"
    copy_cpp_package(prefix, moved)
    build = tmp_path / "build-moved"
    log = cmake_build(REPO / "examples" / "cpp", build, moved, "-DCMAKE_CXX_FLAGS=-march=native")
    assert _same(cache_value(build, "mobman_DIR"), _cmake_files(moved)[0].parent)
    library = next(moved.glob("lib*/libmobman.a"))
    assert str(library) in log or os.path.realpath(library) in log, log
    assert str(prefix / library.relative_to(moved)) not in log
    _run_example(build, moved / "share" / "mobman" / "lwa3.urdf")
