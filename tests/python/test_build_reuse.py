"""The README's two commands reuse one build (Makefile: install). pip builds
without isolation, so the CMake cache of the package's build tree
(build/<wheel tag>) names only paths that outlive the build: an isolated
build's requirements (pybind11, numpy, pybind11-stubgen) live in a temporary
directory that pip deletes, and every rerun then reconfigured against new
paths and recompiled everything. Checked here on the cache, instead of by
building twice (minutes); a Ninja dry run cannot say it either, since the
globs' check (CONFIGURE_DEPENDS) always schedules a CMake rerun first."""
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TAG = f"cp{sys.version_info.major}{sys.version_info.minor}"


def _build_tree() -> Path:
    trees = sorted(ROOT.glob(f"build/{TAG}-*/CMakeCache.txt"))
    if not trees:
        pytest.skip("the package was not built in this source tree (make install builds it here)")
    return trees[0].parent


# The wheel's staging tree, new on every build by design: only install rules use it.
STAGING = re.compile(r"CMAKE_INSTALL_PREFIX|SKBUILD_\w+_DIR")


def test_cached_paths_outlive_the_build():
    cache = (_build_tree() / "CMakeCache.txt").read_text()
    entries = re.findall(r"^(\w+):(?:PATH|FILEPATH)=(/[^;\n]*)$", cache, flags=re.M)
    paths = [p for key, p in entries if not STAGING.fullmatch(key)]
    gone = sorted({p for p in paths if not Path(p).exists()})
    assert paths and not gone, f"the build's cache names paths that are gone (an isolated build?): {gone}"

