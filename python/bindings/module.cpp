// mobman._core: the C++ kernels seen from Python. The friendly API is in
// python/mobman (mobman.Arm subclasses _core.Arm).
#include "binders.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "mobman C++ core: models, kinematics and dynamics kernels";
  py::register_exception<mobman::ModelError>(m, "ModelError", PyExc_ValueError);
  m.attr("MAX_DOF") = mobman::kMaxDof;
  mobman::py_bind::PyArm arm(m, "Arm", "Serial chain of revolute joints (constant model).");
  mobman::py_bind::bind_model(m, arm);
  mobman::py_bind::bind_kinematics(arm);
  mobman::py_bind::bind_base(m);
  mobman::py_bind::bind_ik(arm);
  mobman::py_bind::bind_control(m);
  mobman::py_bind::bind_mrac(m);
  mobman::py_bind::bind_base_mrac(m);
  mobman::py_bind::bind_direct_mrac(m);
  mobman::py_bind::bind_arm_tracking(m);
  mobman::py_bind::bind_dynamics(arm);
}
