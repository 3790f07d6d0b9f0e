"""The README's snippets run as written: the Python ones in this interpreter,
the C++ one built against the pip-installed package with find_package(mobman)."""
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

from installed_cpp import REPO, cmake_build, installed_prefix

README = Path(__file__).resolve().parents[2] / "README.md"


def _python_blocks():
    return re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)


def _cpp_blocks():
    return re.findall(r"```cpp\n(.*?)```", README.read_text(), flags=re.S)


def test_readme_has_python_examples():
    assert len(_python_blocks()) >= 2


def _run_python_blocks():
    """Each Python block run as written, in a namespace of its own."""
    spaces = []
    for block in _python_blocks():
        spaces.append({})
        exec(compile(block, str(README), "exec"), spaces[-1])
    return spaces


def test_readme_python_snippets_do_what_their_comments_say():
    kinematics, api, loop = _run_python_blocks()
    # T: z = 1.2902 m; J 6x7; batches (1000, 4, 4)
    assert kinematics["T"].shape == (4, 4) and kinematics["T"][:3, 3] == pytest.approx([0, 0, 1.2902], abs=1e-12)
    assert kinematics["J"].shape == (6, 7) and kinematics["Ts"].shape == (1000, 4, 4)
    a = api
    arm, q, qd, qdd = a["arm"], a["q"], a["qd"], a["qdd"]
    assert a["frames"].shape == (8, 4, 4) and a["J_ee"].shape == (6, 7) and a["Q"].shape == (8, 7)
    np.testing.assert_allclose(a["frames"][-1], arm.fk(q), atol=1e-15)  # the last frame is the flange
    assert a["psi_ranges"] and np.abs(arm.fk(a["q2"]) - arm.fk(q)).max() < 1e-10  # a solution of the same pose
    assert a["Y"].shape == (7, 91)
    np.testing.assert_allclose(a["Y"] @ arm.dynamic_parameters(), a["tau"] + arm.friction(qd), atol=1e-9)
    np.testing.assert_allclose(a["M"] @ qdd + a["C"] @ qd + arm.gravity(q), a["tau"], atol=1e-9)  # rnea = M qdd + C qd + g
    assert a["A"].shape == (14, 14) and a["B"].shape == (14, 7)
    assert a["kinetic"] == pytest.approx(0.5 * qd @ a["M"] @ qd, rel=1e-12)
    # the end-effector in the world is the base pose @ mount @ arm.fk(q); J_n is (6, 9)
    c, s = np.cos(0.3), np.sin(0.3)
    base_pose = np.array([[c, -s, 0, 1.0], [s, c, 0, 2.0], [0, 0, 1, 0], [0, 0, 0, 1]])
    np.testing.assert_allclose(a["T_world"], base_pose @ a["mm"].mount @ arm.fk(q), atol=1e-12)
    assert a["Jn"].shape == (6, 9)
    np.testing.assert_allclose(a["Mw"], a["Mw"].T, atol=1e-12)
    assert a["Mw"].shape == (10, 10) and a["loads"].shape == (4,) and (a["loads"] > 0).all()
    assert a["ride"]["status"] == "ok" and a["ride"]["q"].shape == (1000, 10)
    assert a["ride"]["mass"][-1] == pytest.approx(a["ride"]["mass"][0] + 2.0)  # the payload is held from 0.5 s
    # v = 0.5 m/s, omega = 0.2 rad/s (3.86): wheel speeds (v -+ c omega) / r, c = 0.31 m, r = 0.265 m
    assert (a["wl"], a["wr"]) == pytest.approx(((0.5 - 0.062) / 0.265, (0.5 + 0.062) / 0.265), rel=1e-12)
    assert (a["v"], a["w"]) == pytest.approx((0.5, 0.2), rel=1e-12)
    assert a["e"] == pytest.approx(1.3e-5, rel=0.05)  # "position error at 60 s"
    wm = a["wm"]
    assert wm.settling_time() == pytest.approx(2.0, rel=1e-9) and wm.overshoot_pct == pytest.approx(5.0, abs=1e-9)
    assert a["g"].theta2 == pytest.approx(14.14 * 150.0, rel=1e-12)  # (4.5): theta2 = +14.14 m
    assert a["est"].estimate[0] < 175.0  # z = 300 with phi = 2 says m = 150
    assert loop["run"].log["pose"].shape == (20000, 3)
    assert {"t", "pose", "body_velocity", "current", "velocity_command", "tracking_error"} <= set(loop["run"].log)
    with pytest.raises(ValueError, match="velocity_bandwidth"):  # "a bad value is a ValueError naming the key"
        loop["gains"].velocity.velocity_bandwidth = -1.0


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
