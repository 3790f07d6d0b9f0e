#pragma once
// The concepts of the simulation loop (sim/loop.hpp), stated once, with the
// traits that check them at compile time (experiments/components.hpp
// static_asserts every plant, controller and reference of the library).
// Everything called in the loop is real-time safe: noexcept, no allocation,
// no I/O. Construction (configuration time) validates and may throw
// ModelError.
//
//   Plant
//     using State       = Eigen::Matrix<double, N, 1>;   fixed size
//     using Input       = a fixed-size Eigen vector (actuator commands)
//     using Measurement = what the controller sees
//     static constexpr int kPositions;   leading entries of State integrated
//                                        from the others (semi-implicit Euler)
//     State derivative(const State& x, const Input& u, double t) const noexcept;
//     Measurement measure(const State& x) const noexcept;
//   optional:
//     State constrain(const State& x) const noexcept;  after every integration
//       step: keeps states that live in a set (projected estimates) inside it
//
//   Reference
//     using Sample = desired state and its analytic derivatives
//     Sample sample(double t) const noexcept;
//
//   Controller (sampled: runs once per control period, may keep state)
//     Plant::Input step(const Plant::Measurement& y, const Reference::Sample& r, double t) noexcept;
//
//   ContinuousController (its filters and estimates are integrated with the
//   plant, sim/closed_loop.hpp makes the pair one Plant)
//     using State = Eigen::Matrix<double, Nc, 1>;
//     State initial_state() const noexcept;
//     Plant::Input output(const State& xc, const Measurement& y, const Sample& r, double t) const noexcept;
//     State derivative(const State& xc, const Measurement& y, const Input& u, const Sample& r,
//                      double t) const noexcept;
//     State constrain(const State& xc) const noexcept;
//
//   Recording (optional on every component; sim/recorder.hpp logs whatever
//   the components of a run declare):
//     void channels(sim::Log& log) const;        adds its channels (configuration time)
//     Plant:                record(sim::LogRow& row, const State& x, const Input& u, double t) const noexcept;
//     Reference:            record(sim::LogRow& row, const Sample& r) const noexcept;
//     Controller:           record(sim::LogRow& row) const noexcept;   its signals of the last step
//     ContinuousController: record(sim::LogRow& row, const State& xc, const Sample& r) const noexcept;
//   record writes the declared channels in the order channels() added them.
#include <type_traits>
#include <utility>

namespace mobman::sim {
class Log;
class LogRow;
}  // namespace mobman::sim

namespace mobman {

namespace concepts_detail {
template <class T>
const T& c() noexcept;  // declval of a const lvalue
template <class T>
T& m() noexcept;
}  // namespace concepts_detail

template <class P, class = void>
struct is_plant : std::false_type {};
template <class P>
struct is_plant<P, std::void_t<typename P::State, typename P::Input, typename P::Measurement, decltype(P::kPositions),
                               decltype(concepts_detail::c<P>().derivative(
                                   concepts_detail::c<typename P::State>(), concepts_detail::c<typename P::Input>(), 0.0)),
                               decltype(concepts_detail::c<P>().measure(concepts_detail::c<typename P::State>()))>>
    : std::bool_constant<
          std::is_same_v<decltype(concepts_detail::c<P>().derivative(concepts_detail::c<typename P::State>(),
                                                                     concepts_detail::c<typename P::Input>(), 0.0)),
                         typename P::State> &&
          noexcept(concepts_detail::c<P>().derivative(concepts_detail::c<typename P::State>(),
                                                      concepts_detail::c<typename P::Input>(), 0.0)) &&
          noexcept(concepts_detail::c<P>().measure(concepts_detail::c<typename P::State>()))> {};

template <class R, class = void>
struct is_reference : std::false_type {};
template <class R>
struct is_reference<R, std::void_t<typename R::Sample, decltype(concepts_detail::c<R>().sample(0.0))>>
    : std::bool_constant<std::is_same_v<decltype(concepts_detail::c<R>().sample(0.0)), typename R::Sample> &&
                         noexcept(concepts_detail::c<R>().sample(0.0))> {};

// C drives plant P tracking reference R as a sampled controller.
template <class C, class P, class R, class = void>
struct is_controller_for : std::false_type {};
template <class C, class P, class R>
struct is_controller_for<C, P, R,
                         std::void_t<decltype(concepts_detail::m<C>().step(
                             concepts_detail::c<typename P::Measurement>(), concepts_detail::c<typename R::Sample>(), 0.0))>>
    : std::bool_constant<std::is_same_v<std::decay_t<decltype(concepts_detail::m<C>().step(
                                            concepts_detail::c<typename P::Measurement>(),
                                            concepts_detail::c<typename R::Sample>(), 0.0))>,
                                        typename P::Input> &&
                         noexcept(concepts_detail::m<C>().step(concepts_detail::c<typename P::Measurement>(),
                                                               concepts_detail::c<typename R::Sample>(), 0.0))> {};

// C drives plant P tracking reference R as a continuous-time controller.
template <class C, class P, class R, class = void>
struct is_continuous_controller_for : std::false_type {};
template <class C, class P, class R>
struct is_continuous_controller_for<
    C, P, R,
    std::void_t<typename C::State, decltype(concepts_detail::c<C>().initial_state()),
                decltype(concepts_detail::c<C>().output(concepts_detail::c<typename C::State>(),
                                                        concepts_detail::c<typename P::Measurement>(),
                                                        concepts_detail::c<typename R::Sample>(), 0.0)),
                decltype(concepts_detail::c<C>().derivative(
                    concepts_detail::c<typename C::State>(), concepts_detail::c<typename P::Measurement>(),
                    concepts_detail::c<typename P::Input>(), concepts_detail::c<typename R::Sample>(), 0.0)),
                decltype(concepts_detail::c<C>().constrain(concepts_detail::c<typename C::State>()))>>
    : std::bool_constant<
          std::is_same_v<decltype(concepts_detail::c<C>().output(concepts_detail::c<typename C::State>(),
                                                                 concepts_detail::c<typename P::Measurement>(),
                                                                 concepts_detail::c<typename R::Sample>(), 0.0)),
                         typename P::Input> &&
          std::is_same_v<decltype(concepts_detail::c<C>().derivative(
                             concepts_detail::c<typename C::State>(), concepts_detail::c<typename P::Measurement>(),
                             concepts_detail::c<typename P::Input>(), concepts_detail::c<typename R::Sample>(), 0.0)),
                         typename C::State> &&
          noexcept(concepts_detail::c<C>().output(concepts_detail::c<typename C::State>(),
                                                  concepts_detail::c<typename P::Measurement>(),
                                                  concepts_detail::c<typename R::Sample>(), 0.0)) &&
          noexcept(concepts_detail::c<C>().derivative(
              concepts_detail::c<typename C::State>(), concepts_detail::c<typename P::Measurement>(),
              concepts_detail::c<typename P::Input>(), concepts_detail::c<typename R::Sample>(), 0.0)) &&
          noexcept(concepts_detail::c<C>().constrain(concepts_detail::c<typename C::State>()))> {};

// Optional parts.
template <class P, class = void>
struct has_constrain : std::false_type {};
template <class P>
struct has_constrain<P, std::void_t<decltype(concepts_detail::c<P>().constrain(concepts_detail::c<typename P::State>()))>>
    : std::true_type {};

template <class T, class = void>
struct has_channels : std::false_type {};
template <class T>
struct has_channels<T, std::void_t<decltype(concepts_detail::c<T>().channels(concepts_detail::m<sim::Log>()))>>
    : std::true_type {};

}  // namespace mobman
