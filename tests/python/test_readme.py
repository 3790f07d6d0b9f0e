"""The README's snippets run as written: the Python ones in this interpreter,
the C++ one built against the pip-installed package with find_package(mobman)."""
import re
import subprocess
from pathlib import Path

import numpy as np

from installed_cpp import REPO, cmake_build, installed_prefix

README = Path(__file__).resolve().parents[2] / "README.md"


def _python_blocks():
    return re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)


def _cpp_blocks():
    return re.findall(r"```cpp\n(.*?)```", README.read_text(), flags=re.S)


def test_readme_has_python_examples():
    assert len(_python_blocks()) >= 2


def test_readme_python_snippets_run():
    for block in _python_blocks():
        exec(compile(block, str(README), "exec"), {})


# The snippet is a fragment: its #include lines go first, its statements into
# main(), followed by the checks of what its comments claim.
CPP_MAIN = """#include <cstdio>
#include <type_traits>
#include "alloc_counter.hpp"
{includes}
int main() {{
{body}
  // T.p = (0, 0, 1.2902)
  std::printf("T.p = %.17g %.17g %.17g\\n", T.p.x(), T.p.y(), T.p.z());
  // mobman::jacobian: no allocation, noexcept
  // (of the call itself: q's conversion to Eigen::Ref may throw in principle)
  const Eigen::Ref<const Eigen::VectorXd> q_ref(q);
  static_assert(noexcept(mobman::jacobian(arm, q_ref, J)), "mobman::jacobian is not noexcept");
  const std::size_t before = mobman::test::allocation_count();
  std::printf("allocations before: %zu\\n", before);  // the counter works: loading allocates
  mobman::jacobian(arm, q, J);
  std::printf("allocations in jacobian: %zu\\n", mobman::test::allocation_count() - before);
  std::printf("J = %td x %td\\n", J.rows(), J.cols());
}}
"""

CPP_PROJECT = """cmake_minimum_required(VERSION 3.20)
project(readme_snippet LANGUAGES CXX)
find_package(mobman REQUIRED)
add_executable(readme_snippet readme_snippet.cpp {alloc_counter})
target_include_directories(readme_snippet PRIVATE {tests_cpp})
target_link_libraries(readme_snippet PRIVATE mobman::core)
file(WRITE ${{CMAKE_BINARY_DIR}}/mobman_vars.txt "${{mobman_LWA3_URDF}}\n${{mobman_COMPILE_DEFINITIONS}}\n")
"""


def test_readme_cpp_snippet_runs(tmp_path):
    """Builds the README's C++ snippet against the installed package (under make
    test, the .venv that the README names; see test_cpp_package.py) and runs it
    from a folder whose .venv is that environment, as the snippet's relative
    URDF path expects."""
    (block,) = _cpp_blocks()
    lines = block.splitlines()
    includes = [line for line in lines if line.startswith("#include")]
    body = [line for line in lines if not line.startswith("#include")]
    assert includes and body
    source = tmp_path / "src"
    source.mkdir()
    (source / "readme_snippet.cpp").write_text(
        CPP_MAIN.format(includes="\n".join(includes), body="\n".join("  " + line for line in body)))
    tests_cpp = REPO / "tests" / "cpp"
    (source / "CMakeLists.txt").write_text(CPP_PROJECT.format(
        alloc_counter=(tests_cpp / "test_alloc_counter.cpp").as_posix(), tests_cpp=tests_cpp.as_posix()))
    prefix = installed_prefix()
    build = tmp_path / "build"
    cmake_build(source, build, prefix)
    urdf, definitions = (build / "mobman_vars.txt").read_text().splitlines()
    assert Path(urdf).samefile(prefix / "share" / "mobman" / "lwa3.urdf")
    assert definitions == "EIGEN_MAX_ALIGN_BYTES=16"
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    (run_dir / ".venv").symlink_to(prefix, target_is_directory=True)
    out = subprocess.run([build / "readme_snippet"], cwd=run_dir, capture_output=True, text=True,
                         check=True).stdout
    values = dict(line.split(" = ", 1) for line in out.splitlines() if " = " in line)
    np.testing.assert_allclose([float(v) for v in values["T.p"].split()], [0, 0, 1.2902], atol=1e-12)
    assert values["J"] == "6 x 7"
    assert "allocations before: 0" not in out and "allocations in jacobian: 0" in out, out
