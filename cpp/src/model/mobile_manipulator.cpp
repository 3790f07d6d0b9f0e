#include "mobman/model/mobile_manipulator.hpp"

namespace mobman {

MobileManipulator::MobileManipulator(ArmModel arm, BaseParams base, BaseBody body, Pose mount,
                                     WholeBodyLimits limits, std::string name, std::string base_link)
    : arm_(std::move(arm)),
      base_(base),
      body_(body),
      mount_(mount),
      limits_(limits),
      name_(std::move(name)),
      base_link_(std::move(base_link)) {
  // (an ArmModel is valid by construction)
  base_.validate();
  validate(body_, "base_body");
  validate_pose(mount_, "mount");
  validate(limits_, "limits");
  validate_name(name_, "name");
  validate_name(base_link_, "base_link");
  bool clash = base_link_ == arm_.base_link() || base_link_ == arm_.tip_link();
  for (const Joint& j : arm_.joints()) clash = clash || base_link_ == j.link_name;
  if (clash) throw ModelError("base_link: '" + base_link_ + "' is a link of the arm; the base needs its own name");
  const Inertial body_inertial = base_body_inertial();
  validate_inertial(body_inertial, "base_body");
  base_inertia_ = body_inertia(body_inertial);
}

Inertial MobileManipulator::base_body_inertial() const {
  Inertial in;
  in.mass = base_.mass;
  in.com = Eigen::Vector3d(0.0, 0.0, body_.com_height);
  in.inertia = Eigen::Vector3d(body_.roll_inertia, body_.pitch_inertia, base_.yaw_inertia).asDiagonal();
  return in;
}

MobileManipulator with_flange_payload(const MobileManipulator& model, const Inertial& payload,
                                      const std::string& where) {
  validate_inertial_part(payload, where);
  if (!(payload.mass > 0.0)) throw ModelError(where + ".mass: must be > 0 kg, got " + format_value(payload.mass));
  const ArmModel& arm = model.arm();
  std::vector<Joint> joints = arm.joints();
  Inertial& last = joints.back().link;
  last = combine(last, transform(payload, arm.tip_placement()));
  ArmModel loaded(arm.name(), arm.base_link(), arm.tip_link(), std::move(joints), arm.tip_placement(),
                  arm.extraction());
  return MobileManipulator(std::move(loaded), model.base(), model.body(), model.mount(), model.limits(),
                           model.name(), model.base_link());
}

}  // namespace mobman
