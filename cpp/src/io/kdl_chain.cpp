#include "mobman/io/kdl_chain.hpp"

namespace mobman {
namespace {

KDL::Frame to_kdl(const Pose& P) {
  return KDL::Frame(KDL::Rotation(P.R(0, 0), P.R(0, 1), P.R(0, 2), P.R(1, 0), P.R(1, 1), P.R(1, 2), P.R(2, 0),
                                  P.R(2, 1), P.R(2, 2)),
                    KDL::Vector(P.p.x(), P.p.y(), P.p.z()));
}

}  // namespace

KDL::Chain to_kdl_chain(const ArmModel& model) {
  KDL::Chain chain;
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joint(i);
    const KDL::Frame f = to_kdl(j.placement);
    const Eigen::Matrix3d& I = j.link.inertia;
    const KDL::RigidBodyInertia inertia(
        j.link.mass, KDL::Vector(j.link.com.x(), j.link.com.y(), j.link.com.z()),
        KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
    // The joint turns about its frame's z axis through its origin; the
    // segment's tip frame is then the link frame, where the inertia lives.
    chain.addSegment(KDL::Segment(j.link_name, KDL::Joint(j.name, f.p, f.M.UnitZ(), KDL::Joint::RotAxis), f, inertia));
  }
  chain.addSegment(KDL::Segment(model.tip_link(), KDL::Joint(KDL::Joint::None), to_kdl(model.tip_placement())));
  return chain;
}

}  // namespace mobman
