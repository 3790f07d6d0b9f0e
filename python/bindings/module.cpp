// mobman._core: the C++ library seen from Python, one submodule per role
// (plants, control, references, sim, experiments); the model and its kernels
// are the classes Arm and SkidSteer at the top. The friendly API is the
// package python/mobman (mobman.Arm subclasses _core.Arm).
#include "expose.hpp"

namespace py = pybind11;

namespace mobman::py_bind {
void expose_options(py::module_& m);  // expose_options.cpp
}

PYBIND11_MODULE(_core, m) {
  using namespace mobman::py_bind;
  m.doc() = "mobman C++ core: models, kinematics and dynamics kernels, plants, controllers, references, the loop";
  py::register_exception<mobman::ModelError>(m, "ModelError", PyExc_ValueError);
  m.attr("MAX_DOF") = mobman::kMaxDof;
  m.def("_real_array", [](py::handle a, const std::string& name) { return as_batch(a, name.c_str(), {}).array; },
        py::arg("a"), py::arg("name"),
        "a as a float64 array through the boundary's conversion (TypeError, ValueError naming `name`): for "
        "Python code that combines arguments before passing them on.");
  PyArm arm(m, "Arm", "Serial chain of revolute joints (constant model).");
  PyMobileManipulator mm(m, "MobileManipulator",
                         "An arm on the skid-steer base through a fixed mount (constant model, seed §3.4).");
  expose_base(m);  // first: the mobile manipulator's signatures name the base's class
  expose_model(m, arm, mm);
  expose_kinematics(arm, mm);
  expose_ik(arm);
  expose_dynamics(arm);
  expose_whole_body_dynamics(mm);
  py::module_ control = m.def_submodule("control", "Controllers and their options (cpp/include/mobman/control).");
  expose_control(control);
  py::module_ plants = m.def_submodule("plants", "Plants and their options (cpp/include/mobman/plants).");
  expose_plants(plants);
  py::module_ references = m.def_submodule("references", "References (cpp/include/mobman/references).");
  expose_references(references);
  py::module_ sim = m.def_submodule("sim", "The loop: settings, run() and its result (cpp/include/mobman/sim).");
  expose_sim(sim);
  py::module_ experiments = m.def_submodule("experiments", "The experiments of the scenarios (cpp/include/mobman/experiments).");
  expose_experiments(experiments);
  expose_whole_body(m, control, plants, references, experiments);
  expose_traction(m, control, plants, references, experiments);
  py::module_ options = m.def_submodule("options", "The domain of a number, for keys read in Python (mobman/options.hpp).");
  expose_options(options);
}
