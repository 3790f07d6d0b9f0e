#pragma once
// The numeric domain of an arm model, checked once at construction (ArmModel,
// validate_inertial, io/urdf.hpp): physically generous bounds (a 1 km, 1000 t
// arm is accepted), small enough that the kernels' products of lengths,
// masses and speeds stay far from overflow, so that finite inputs give finite
// outputs. Limits and friction may also be +inf where a value is "unknown"
// (JointLimits); every finite value must lie within its bound.
namespace mobman::model_domain {

inline constexpr double kLength = 1e3;          // |x|, |y|, |z| of placements, centres of mass, URDF origins [m]
inline constexpr double kAngle = 1e3;           // |alpha|, |theta_offset| of a DH row [rad]
inline constexpr double kMassMin = 1e-6;        // [kg]
inline constexpr double kMassMax = 1e6;         // [kg]
inline constexpr double kInertiaMin = 1e-12;    // smallest principal moment about the CoM [kg m^2]
inline constexpr double kInertiaMax = 1e12;     // largest principal moment (kMassMax * kLength^2) [kg m^2]
inline constexpr double kPosition = 1e4;        // |lower|, |upper| joint position limits when finite [rad]
inline constexpr double kVelocity = 1e4;        // joint velocity limit, Stribeck and smoothing velocities [rad/s]
inline constexpr double kAcceleration = 1e8;    // joint acceleration limit [rad/s^2]
inline constexpr double kTorque = 1e8;          // torque limits, Coulomb and static friction [N m]
inline constexpr double kViscous = 1e8;         // viscous friction [N m s/rad]

}  // namespace mobman::model_domain
