#pragma once
// Every plant, controller and reference of the library, as type lists: the
// compositions that sim::run accepts from Python (python/bindings/
// expose_sim.cpp dispatches over these lists), checked here once against the
// concepts of control/interface.hpp. A new component is added to its list.
#include <tuple>

#include "mobman/control/adaptive/planar_direct_mrac.hpp"
#include "mobman/control/adaptive/planar_mrac.hpp"
#include "mobman/control/arm/computed_torque.hpp"
#include "mobman/control/arm/pd_gravity.hpp"
#include "mobman/control/base/base_tracking_controller.hpp"
#include "mobman/control/base/velocity_command.hpp"
#include "mobman/control/interface.hpp"
#include "mobman/control/whole_body/mobile_manipulation_controller.hpp"
#include "mobman/control/whole_body/whole_body_controller.hpp"
#include "mobman/plants/arm_plant.hpp"
#include "mobman/plants/constrained_plant.hpp"
#include "mobman/plants/decoupled_planar_plant.hpp"
#include "mobman/plants/free_body_plant.hpp"
#include "mobman/plants/whole_body_kinematic_plant.hpp"
#include "mobman/plants/whole_body_plant.hpp"
#include "mobman/references/base_steps.hpp"
#include "mobman/references/base_trajectory.hpp"
#include "mobman/references/joint_reference.hpp"
#include "mobman/references/whole_body_task.hpp"

namespace mobman::components {

using Plants =
    std::tuple<ArmPlant, FreeBodyPlant, ConstrainedPlant, DecoupledPlanarPlant, WholeBodyKinematicPlant, WholeBodyPlant>;
using Controllers =
    std::tuple<ComputedTorque, PdGravity, PiBaseTracking, MracBaseTracking, MracVelocityStep, WholeBodyController,
               MobileManipulationController>;
using ContinuousControllers = std::tuple<PlanarMrac, PlanarDirectMrac>;
using References = std::tuple<JointReference, BaseTrajectory, PoseStep, NoBaseMotion, WholeBodyTask>;

namespace detail {
template <class... P>
constexpr bool all_plants(std::tuple<P...>*) {
  return (is_plant<P>::value && ...);
}
template <class... R>
constexpr bool all_references(std::tuple<R...>*) {
  return (is_reference<R>::value && ...);
}
}  // namespace detail

static_assert(detail::all_plants(static_cast<Plants*>(nullptr)), "a plant does not satisfy the Plant concept");
static_assert(detail::all_references(static_cast<References*>(nullptr)),
              "a reference does not satisfy the Reference concept");
static_assert(is_controller_for<ComputedTorque, ArmPlant, JointReference>::value);
static_assert(is_controller_for<PdGravity, ArmPlant, JointReference>::value);
static_assert(is_controller_for<PiBaseTracking, FreeBodyPlant, BaseTrajectory>::value);
static_assert(is_controller_for<PiBaseTracking, ConstrainedPlant, BaseTrajectory>::value);
static_assert(is_controller_for<MracBaseTracking, FreeBodyPlant, BaseTrajectory>::value);
static_assert(is_controller_for<MracVelocityStep, FreeBodyPlant, NoBaseMotion>::value);
static_assert(is_controller_for<WholeBodyController, WholeBodyKinematicPlant, WholeBodyTask>::value);
static_assert(is_controller_for<MobileManipulationController, WholeBodyPlant, WholeBodyTask>::value);
static_assert(is_continuous_controller_for<PlanarMrac, DecoupledPlanarPlant, BaseTrajectory>::value);
static_assert(is_continuous_controller_for<PlanarDirectMrac, DecoupledPlanarPlant, PoseStep>::value);

}  // namespace mobman::components
