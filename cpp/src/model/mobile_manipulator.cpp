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
}

}  // namespace mobman
