#pragma once
// Log: named channels of fixed width, each a preallocated row-major array of
// `rows` samples. Built (and allocated) at configuration time; put() in the
// loop only writes into the arrays (noexcept, no allocation). Channels are
// addressed by the index returned by add() so the loop never looks up names;
// LogRow writes one sample of consecutive channels in the order they were
// added (the components' record(), control/interface.hpp).
#include <Eigen/Core>
#include <cassert>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace mobman::sim {

// A number of control periods, or a row of a log. 64-bit, so that duration /
// dt is never narrowed (wrapped) before it is compared with the cap
// (kMaxSteps, sim/loop.hpp).
using StepCount = std::int64_t;

class Log {
 public:
  struct Channel {
    std::string name;
    int width = 1;
    std::vector<double> data;  // rows x width, row-major
  };

  explicit Log(StepCount rows) : rows_(rows) {
    if (rows < 0) throw std::invalid_argument("Log: rows must be >= 0, got " + std::to_string(rows));
  }

  // Adds a channel of `width` values per sample; returns its index.
  int add(const std::string& name, int width) {
    if (width < 1) throw std::invalid_argument("Log: channel '" + name + "' width must be >= 1");
    for (const Channel& c : channels_)
      if (c.name == name) throw std::invalid_argument("Log: duplicate channel '" + name + "'");
    channels_.push_back({name, width, std::vector<double>(static_cast<size_t>(rows_) * width, 0.0)});
    return static_cast<int>(channels_.size()) - 1;
  }

  // A channel's name and width, for adding a component's channels in one call.
  struct Spec {
    std::string name;
    int width = 1;
  };
  // Adds the channels in order, each as add(name, width): add({{"q", 7}, {"qd", 7}}).
  void add(std::initializer_list<Spec> specs) {
    for (const Spec& s : specs) add(s.name, s.width);
  }

  StepCount rows() const noexcept { return rows_; }
  const std::vector<Channel>& channels() const noexcept { return channels_; }
  const Channel& channel(const std::string& name) const {
    for (const Channel& c : channels_)
      if (c.name == name) return c;
    throw std::out_of_range("Log: no channel '" + name + "'");
  }

  double* row(int channel, StepCount k) noexcept {
    Channel& c = channels_[static_cast<size_t>(channel)];
    return c.data.data() + static_cast<size_t>(k) * c.width;
  }
  void put(int channel, StepCount k, double v) noexcept { row(channel, k)[0] = v; }
  template <class Derived>
  void put(int channel, StepCount k, const Eigen::MatrixBase<Derived>& v) noexcept {
    assert(v.size() == channels_[static_cast<size_t>(channel)].width);
    double* r = row(channel, k);
    for (Eigen::Index i = 0; i < v.size(); ++i) r[i] = v(i);
  }

 private:
  StepCount rows_ = 0;
  std::vector<Channel> channels_;
};

// One sample (row k) of a log, written channel after channel from `first`:
// each value put() is given fills the next channel (its width of values), so
// put(q, qd) is put(q) then put(qd). A value is a double, a bool (1 or 0) or
// an Eigen vector. noexcept.
class LogRow {
 public:
  LogRow(Log& log, StepCount k, int first = 0) noexcept : log_(log), k_(k), channel_(first) {}
  template <class... Values>
  void put(const Values&... values) noexcept {
    (write(values), ...);
  }
  int next_channel() const noexcept { return channel_; }

 private:
  void write(double v) noexcept { log_.put(channel_++, k_, v); }
  template <class Derived>
  void write(const Eigen::MatrixBase<Derived>& v) noexcept {
    log_.put(channel_++, k_, v);
  }
  void write(bool b) noexcept { write(b ? 1.0 : 0.0); }

  Log& log_;
  StepCount k_;
  int channel_;
};

}  // namespace mobman::sim
