// Construction, URDF in/out and the model's constant properties.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "expose.hpp"
#include "mobman/model/joint_limits.hpp"
#include "mobman/model/model_scaling.hpp"
#include "options.hpp"
#include "mobman/dynamics/environment.hpp"
#include "mobman/io/mjcf.hpp"
#include "mobman/io/urdf.hpp"

namespace mobman::py_bind {
namespace {

// [f(joint) for every joint of a], in chain order.
template <class F>
py::list per_joint(const ArmModel& a, F&& f) {
  py::list out;
  for (const Joint& j : a.joints()) out.append(f(j));
  return out;
}

// One name of every joint, in chain order (a list of str in Python): Joint::name or Joint::link_name.
std::vector<std::string> joint_strings(const ArmModel& a, std::string Joint::*field) {
  std::vector<std::string> v;
  for (const Joint& j : a.joints()) v.push_back(j.*field);
  return v;
}

Eigen::Matrix3d matrix3(py::handle h, const std::string& name) {
  const Batch b = as_batch(h, name.c_str(), {3, 3});
  if (!b.batch_shape.empty()) throw py::value_error(name + ": expected shape (3,3)");
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(b.array.data());
}

Eigen::Vector3d vector3(py::handle h, const std::string& name) {
  const Batch b = as_batch(h, name.c_str(), {3});
  if (!b.batch_shape.empty()) throw py::value_error(name + ": expected shape (3,)");
  return Eigen::Map<const Eigen::Vector3d>(b.array.data());
}

double number(const py::dict& d, const char* key, const std::string& where, double fallback) {
  if (!d.contains(key)) return fallback;
  return as_number(d[key], where + "." + key);
}

// A joint from a dict with keys name, link, mass, com (3,), inertia (3,3) and
// optional limits lower, upper, velocity, acceleration, torque_nominal, torque_peak
// and friction viscous, coulomb, static_friction (default: coulomb),
// stribeck_velocity, smoothing_velocity (JointFriction).
Joint joint_from_dict(const py::dict& d, size_t i) {
  const std::string where = "joints[" + std::to_string(i) + "]";
  static const char* known[] = {"name", "link", "mass", "com", "inertia", "lower", "upper", "velocity",
                                "acceleration", "torque_nominal", "torque_peak", "viscous", "coulomb",
                                "static_friction", "stribeck_velocity", "smoothing_velocity"};
  for (const auto& [k, _] : d) {
    const std::string key = py::str(k);
    bool ok = false;
    for (const char* kn : known) ok = ok || key == kn;
    if (!ok) throw py::value_error(where + ": unknown key '" + key + "'");
  }
  for (const char* req : {"name", "link", "mass", "com", "inertia"})
    if (!d.contains(req)) throw py::value_error(where + ": missing key '" + std::string(req) + "'");
  Joint j;
  j.name = py::str(d["name"]);
  j.link_name = py::str(d["link"]);
  j.link.mass = number(d, "mass", where, 0.0);
  j.link.com = vector3(d["com"], where + ".com");
  j.link.inertia = matrix3(d["inertia"], where + ".inertia");
  const JointLimits def;
  j.limits.lower = number(d, "lower", where, def.lower);
  j.limits.upper = number(d, "upper", where, def.upper);
  j.limits.velocity = number(d, "velocity", where, def.velocity);
  j.limits.acceleration = number(d, "acceleration", where, def.acceleration);
  j.limits.torque_peak = number(d, "torque_peak", where, def.torque_peak);
  j.limits.torque_nominal = number(d, "torque_nominal", where, j.limits.torque_peak);
  const JointFriction f0;
  j.friction.viscous = number(d, "viscous", where, f0.viscous);
  j.friction.coulomb = number(d, "coulomb", where, f0.coulomb);
  j.friction.static_friction = number(d, "static_friction", where, j.friction.coulomb);
  j.friction.stribeck_velocity = number(d, "stribeck_velocity", where, f0.stribeck_velocity);
  j.friction.smoothing_velocity = number(d, "smoothing_velocity", where, f0.smoothing_velocity);
  return j;
}

// The options of a URDF load: `locked` a dict {joint name: position} or None.
UrdfOptions urdf_options(py::handle locked, bool include_below_tip) {
  UrdfOptions o;
  o.include_below_tip = include_below_tip;
  if (locked.is_none()) return o;
  if (!py::isinstance<py::dict>(locked))
    throw py::type_error("locked: expected a dict {joint name: position}, got " +
                         std::string(py::str(py::type::handle_of(locked).attr("__name__"))));
  for (const auto& [k, v] : locked.cast<py::dict>()) {
    if (!py::isinstance<py::str>(k))
      throw py::type_error("locked: joint names must be str, got " + std::string(py::repr(k)));
    const std::string name = py::str(k);
    o.locked[name] = as_number(v, "locked['" + name + "']");
  }
  return o;
}

const char* kUrdfDoc =
    "Chain from base_link to tip_link of a URDF (io/urdf.hpp). Each moving body includes what hangs off the chain "
    "below it: links through fixed joints, and through revolute, continuous and prismatic joints locked at "
    "locked[name] (default 0; within their limits; a mimic joint follows its master). include_below_tip (default "
    "True: the real robot's mass) keeps the tool, hand and fingers below tip_link in the last body; False leaves "
    "them out, for a tool modelled as a payload. Joints above a base that is not the root are locked the same way "
    "(root_gravity is then the root's gravity in the base frame). merged_links and locked_joints report what was "
    "taken.";

Array limits_array(const VectorJ& v) {
  Array out(std::vector<py::ssize_t>{v.size()});
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

Array matrix4(const Pose& P) {
  Array out(std::vector<py::ssize_t>{4, 4});
  Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(out.mutable_data()) = P.matrix();
  return out;
}

// The mobile manipulator's class: construction from its parts, the parts
// and the whole-robot URDF (its kinematics: expose_kinematics.cpp).
void expose_mobile_manipulator(py::module_& m, PyMobileManipulator& mm) {
  bind_options<BaseBody>(m, "BaseBody", "The base body's CoM height and roll and pitch inertias (model/mobile_manipulator.hpp).");
  bind_options<WholeBodyLimits>(m, "WholeBodyLimits", "The whole robot's base and wheel rate limits.");
  mm.def(py::init([](const ArmModel& arm, const BaseParams& base, py::handle mount, const BaseBody& body,
                     const WholeBodyLimits& limits, const std::string& name, const std::string& base_link) {
           const Batch T = as_batch(mount, "mount", {4, 4});
           if (!T.batch_shape.empty()) throw py::value_error("mount: expected shape (4,4)");
           const Eigen::Matrix4d M = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(T.array.data());
           if (M.row(3) != Eigen::RowVector4d(0, 0, 0, 1))
             throw py::value_error("mount: the last row of a homogeneous transform must be [0, 0, 0, 1]");
           return MobileManipulator(arm, base, body, Pose::from_matrix(M), limits, name, base_link);
         }),
         py::arg("arm"), py::arg("base"), py::arg("mount"), py::arg("base_body"), py::arg("limits"),
         py::arg("name") = "mobile_manipulator", py::arg("base_link") = "mobile_base",
         "The arm mounted on the base: mount (4,4) is the arm's base frame in the base frame B (at ground level "
         "below the base's CoM, x forward, z up) [m]; base_body and limits as BaseBody and WholeBodyLimits.")
      .def_static(
          "mount_from_xyz_rpy",
          [](py::handle xyz, py::handle rpy) {
            Pose P;
            P.p = vecN<3>(xyz, "xyz");
            P.R = rotation_from_roll_pitch_yaw(vecN<3>(rpy, "rpy"));
            return matrix4(P);
          },
          py::arg("xyz"), py::arg("rpy"),
          "The 4x4 transform of a URDF-style origin: xyz [m], rpy [rad] with R = Rz(yaw) Ry(pitch) Rx(roll).")
      .def(py::init([](const MobileManipulator& other) { return other; }), py::arg("model"),
           "Copy of another model (used by subclasses' factories).")
      .def_property_readonly("arm", [](const MobileManipulator& x) { return x.arm(); }, "The arm (a copy).")
      .def_property_readonly("base", [](const MobileManipulator& x) { return x.base(); },
                             "The base (a SkidSteer, a copy).")
      .def_property_readonly("mount", [](const MobileManipulator& x) { return matrix4(x.mount()); },
                             "The arm's base frame in the base frame B (4,4).")
      .def_property_readonly("base_body", &MobileManipulator::body)
      .def_property_readonly("limits", &MobileManipulator::limits)
      .def_property_readonly("name", &MobileManipulator::name)
      .def_property_readonly("base_link", &MobileManipulator::base_link)
      .def_property_readonly("configuration_size", &MobileManipulator::configuration_size,
                             "Entries of q = [x, y, beta, q_a].")
      .def_property_readonly("input_size", &MobileManipulator::input_size, "Entries of eta = [v, omega, qd_a].")
      .def(
          "_with_flange_payload",
          [](const MobileManipulator& x, const RealArg& mass, py::handle com, py::handle inertia) {
            Inertial in;
            in.mass = real(mass, "payload.mass");
            in.com = vector3(com, "payload.com");
            in.inertia = matrix3(inertia, "payload.inertia");
            return with_flange_payload(x, in, "payload");
          },
          py::arg("mass"), py::arg("com"), py::arg("inertia"),
          "The model holding a rigid payload at the flange: mass [kg], com (3,) [m] in the flange frame, inertia "
          "(3,3) about the CoM [kg m^2] (zero: a point mass); ValueError naming payload.<field> for a body that "
          "is not physical.")
      .def("to_urdf", py::overload_cast<const MobileManipulator&>(&to_urdf),
           "URDF text of the whole robot: the base link B, a fixed mount_joint, the arm; the planar motion of B is "
           "not in it (load with a planar root joint: Pinocchio's JointModelPlanar).")
      .def("to_mjcf", py::overload_cast<const MobileManipulator&>(&to_mjcf),
           "MJCF text (MuJoCo) of the whole robot's rigid bodies (io/mjcf.hpp): the base body on joints base_x, "
           "base_y (slides along the world's axes) and base_yaw, the arm fixed at the mount; no geoms, wheels or "
           "ground. MuJoCo's qpos is q, its qvel [x', y', beta', qd_a] (world-frame base rates: nu's [v_x, v_y] "
           "is R(beta)^T [x', y']).");
}

}  // namespace

void expose_model(py::module_& m, PyArm& arm, PyMobileManipulator& mm) {
  bind_options<ModelScaling>(m, "ModelScaling", "A perturbed copy of an arm model (model/model_scaling.hpp).");
  arm.def(py::init([](const ArmModel& other) { return other; }), py::arg("model"),
          "Copy of another model (used by subclasses' factories).")
      .def_static(
          "from_dh_table",
          [](const std::string& name, py::handle dh, const py::list& joints, const std::string& base_link,
             const std::string& tip_link) {
            const Batch t = as_batch(dh, "dh", {4});
            if (t.batch_shape.size() != 1) throw py::value_error("dh: expected shape (n,4): d, a, alpha, theta_offset");
            std::vector<DHRow> rows;
            for (py::ssize_t i = 0; i < t.count; ++i) {
              const double* r = t.item(i, 4);
              rows.push_back(DHRow{r[0], r[1], r[2], r[3]});
            }
            std::vector<Joint> js;
            for (size_t i = 0; i < joints.size(); ++i) {
              if (!py::isinstance<py::dict>(joints[i])) throw py::value_error("joints: expected a list of dicts");
              js.push_back(joint_from_dict(joints[i].cast<py::dict>(), i));
            }
            return ArmModel::from_dh(name, rows, std::move(js), base_link, tip_link);
          },
          py::arg("name"), py::arg("dh"), py::arg("joints"), py::arg("base_link") = "base_link",
          py::arg("tip_link") = "flange",
          "Model from a standard DH table (rows d [m], a [m], alpha [rad], theta_offset [rad]) and one dict per "
          "joint: name, link, mass [kg], com (3,) [m] and inertia (3,3) [kg m^2] about the CoM in the link frame, "
          "optional lower, upper [rad], velocity [rad/s], acceleration [rad/s^2], torque_nominal, torque_peak [N m], "
          "friction (seed 3.57) viscous [N m s/rad], coulomb, static_friction [N m], stribeck_velocity, "
          "smoothing_velocity [rad/s].")
      .def_static(
          "from_urdf_file",
          [](const std::string& path, const std::string& base, const std::string& tip, py::handle locked,
             bool include_below_tip) {
            return load_urdf_file(path, base, tip, urdf_options(locked, include_below_tip));
          },
          py::arg("path"), py::arg("base_link"), py::arg("tip_link"), py::kw_only(), py::arg("locked") = py::none(),
          py::arg("include_below_tip").noconvert() = true, kUrdfDoc)
      .def_static(
          "from_urdf_string",
          [](const std::string& xml, const std::string& base, const std::string& tip, py::handle locked,
             bool include_below_tip) {
            return load_urdf_string(xml, base, tip, urdf_options(locked, include_below_tip));
          },
          py::arg("xml"), py::arg("base_link"), py::arg("tip_link"), py::kw_only(), py::arg("locked") = py::none(),
          py::arg("include_below_tip").noconvert() = true, kUrdfDoc)
      .def("to_urdf", py::overload_cast<const ArmModel&>(&to_urdf), "URDF text of this model (17 significant digits: loading it gives the model back).")
      .def("to_mjcf", py::overload_cast<const ArmModel&>(&to_mjcf),
           "MJCF text (MuJoCo) of this model's rigid bodies on a fixed base (io/mjcf.hpp): one body per link with "
           "a hinge about its z, the tip as a site, standard gravity; no geoms, limits, damping or actuators.")
      .def("_scaled", [](const ArmModel& a, const ModelScaling& s) { return scaled_model(a, s, "scaling"); },
           py::arg("scaling"))
      .def("_with_friction_smoothing", [](const ArmModel& a, const RealArg& delta) {
        return with_friction_smoothing(a, real(delta, "smoothing_velocity"), "friction");
      }, py::arg("smoothing_velocity"))
      .def_property_readonly("name", &ArmModel::name)
      .def_property_readonly("base_link", &ArmModel::base_link)
      .def_property_readonly("tip_link", &ArmModel::tip_link)
      .def_property_readonly("dof", &ArmModel::dof, "Number of joints.")
      .def(
          "require_within_limits",
          [](const ArmModel& a, py::handle q, const std::string& name) {
            const Array v = as_float_array(q, name.c_str());
            if (v.ndim() != 1) throw py::value_error(name + ": must have shape (" + std::to_string(a.dof()) +
                                                      ",), got " + shape_str(v));
            require_within_limits(a, Eigen::Map<const Eigen::VectorXd>(v.data(), v.shape(0)), name);
          },
          py::arg("q"), py::arg("name") = "q",
          "ValueError 'name: joint i (its name) at q rad is outside its limits [lower, upper]' unless the "
          "configuration q (dof,) [rad] is within the joint position limits.")
      .def_property_readonly("mass", &ArmModel::total_mass, "Total mass of the moving links [kg].")
      .def_property_readonly("stretched_reach", &ArmModel::stretched_reach,
                             "Base-to-tip distance with the chain stretched along a line [m].")
      .def_property_readonly(
          "merged_links",
          [](const ArmModel& a) {
            py::dict out;
            for (const auto& l : a.extraction().merged_links) out[py::str(l.link)] = l.body;
            return out;
          },
          "{URDF link: link of the moving body it is part of} for every link merged into a body (fixed to it, or "
          "attached through locked joints); empty for a model not taken from a URDF.")
      .def_property_readonly(
          "locked_joints",
          [](const ArmModel& a) {
            py::dict out;
            for (const auto& j : a.extraction().locked_joints) out[py::str(j.name)] = j.position;
            return out;
          },
          "{joint: position [rad; m if prismatic]} of every URDF joint locked: above the base (root first), then off "
          "the chain.")
      .def_property_readonly(
          "root_link", [](const ArmModel& a) { return a.extraction().root_link; },
          "The URDF's root link (the base itself or above it; empty for a model not taken from a URDF).")
      .def_property_readonly(
          "base_in_root", [](const ArmModel& a) { return matrix4(a.extraction().base_in_root); },
          "Pose (4x4) of the base frame in the URDF root's frame, the joints above the base locked.")
      .def_property_readonly(
          "root_gravity", [](const ArmModel& a) { return Eigen::Vector3d(root_gravity(a)); },
          "Standard gravity (0, 0, -9.81) of the URDF root's frame in the base frame [m/s^2]: (0, 0, -9.81) for a "
          "base that is the root or aligned with it; pass it as gravity= for an arm whose base is not.")
      .def_property_readonly("joint_names", [](const ArmModel& a) { return joint_strings(a, &Joint::name); })
      .def_property_readonly("link_names", [](const ArmModel& a) { return joint_strings(a, &Joint::link_name); })
      .def_property_readonly(
          "joint_limits", [](const ArmModel& a) { return py::make_tuple(limits_array(a.lower_limits()), limits_array(a.upper_limits())); },
          "(lower, upper) joint position limits [rad].")
      .def_property_readonly("velocity_limits", [](const ArmModel& a) { return limits_array(a.velocity_limits()); },
                             "Joint speed limits [rad/s] (inf: unknown).")
      .def_property_readonly("acceleration_limits",
                             [](const ArmModel& a) { return limits_array(a.acceleration_limits()); },
                             "Joint acceleration limits [rad/s^2] (inf: unknown).")
      .def_property_readonly("torque_limits", [](const ArmModel& a) { return limits_array(a.torque_limits()); },
                             "Peak joint torques [N m].")
      .def_property_readonly("nominal_torque_limits",
                             [](const ArmModel& a) { return limits_array(a.nominal_torque_limits()); },
                             "Continuous (nominal) joint torques [N m].")
      .def_property_readonly(
          "dh",
          [](const ArmModel& a) -> py::object {
            if (!a.dh()) return py::none();
            const auto& rows = *a.dh();
            Array out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(rows.size()), 4});
            double* o = out.mutable_data();
            for (size_t i = 0; i < rows.size(); ++i) {
              o[4 * i] = rows[i].d;
              o[4 * i + 1] = rows[i].a;
              o[4 * i + 2] = rows[i].alpha;
              o[4 * i + 3] = rows[i].theta_offset;
            }
            return std::move(out);
          },
          "DH table (n,4): d [m], a [m], alpha [rad], theta_offset [rad]; None if not built from DH.")
      .def_property_readonly(
          "placements",
          [](const ArmModel& a) {
            py::list out = per_joint(a, [](const Joint& j) { return matrix4(j.placement); });
            out.append(matrix4(a.tip_placement()));
            return out;
          },
          "Constant placements P_0..P_n (4x4): joint i+1's frame in link i's frame, the last one the tip's.")
      .def_property_readonly(
          "link_inertials",
          [](const ArmModel& a) {
            return per_joint(a, [](const Joint& j) {
              return py::dict(py::arg("mass") = j.link.mass, py::arg("com") = Eigen::Vector3d(j.link.com),
                              py::arg("inertia") = Eigen::Matrix3d(j.link.inertia));
            });
          },
          "Per link: mass [kg], com (3,) [m] in the link frame, inertia (3,3) about the CoM [kg m^2].")
      .def_property_readonly(
          "joint_friction",
          [](const ArmModel& a) {
            return per_joint(a, [](const Joint& j) {
              return py::dict(py::arg("viscous") = j.friction.viscous, py::arg("coulomb") = j.friction.coulomb,
                              py::arg("static_friction") = j.friction.static_friction,
                              py::arg("stribeck_velocity") = j.friction.stribeck_velocity,
                              py::arg("smoothing_velocity") = j.friction.smoothing_velocity);
            });
          },
          "Per joint friction parameters of (3.57): viscous [N m s/rad], coulomb, static_friction [N m], "
          "stribeck_velocity, smoothing_velocity [rad/s].");
  m.def("solid_cylinder_inertia",
        [](const RealArg& mass_arg, const RealArg& diameter_arg, const RealArg& length_arg) {
          const double mass = real(mass_arg, "mass"), diameter = real(diameter_arg, "diameter"),
                       length = real(length_arg, "length");
          for (double v : {mass, diameter, length})
            if (!(v > 0.0)) throw py::value_error("solid_cylinder_inertia: mass, diameter and length must be finite and > 0");
          const Eigen::Matrix3d I = solid_cylinder(mass, diameter, length, Eigen::Vector3d::Zero()).inertia;
          check_finite_output(I.data(), 9, "mass, diameter, length", kKinematicsDomain);
          return I;
        },
        py::arg("mass"), py::arg("diameter"), py::arg("length"),
        "Inertia (3,3) [kg m^2] about the centre of a solid cylinder whose axis is z.");
  m.def("validate_inertia", [](const RealArg& mass, py::handle com, py::handle inertia) {
    Inertial in;
    in.mass = real(mass, "mass");
    in.com = vector3(com, "com");
    in.inertia = matrix3(inertia, "inertia");
    validate_inertial(in, "inertial");
  }, py::arg("mass"), py::arg("com"), py::arg("inertia"),
        "Raise ValueError unless (mass, com, inertia) is a physically valid rigid body.");
  expose_mobile_manipulator(m, mm);
}

}  // namespace mobman::py_bind
