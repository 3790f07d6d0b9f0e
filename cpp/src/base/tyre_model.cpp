#include "mobman/base/tyre_model.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "mobman/math/brent.hpp"
#include "mobman/model/model_error.hpp"

namespace mobman {
namespace {

// Burckhardt's road sets (Kiencke & Nielsen, Automotive Control Systems,
// 2nd ed. 2005, 7.1, after Burckhardt 1993): [c1, c2, c3].
struct RoadSet {
  const char* name;
  double c1, c2, c3;
};
constexpr RoadSet kRoads[] = {{"dry_asphalt", 1.2801, 23.99, 0.52},
                              {"wet_asphalt", 0.857, 33.822, 0.347},
                              {"concrete", 1.1973, 25.168, 0.5373},
                              {"snow", 0.1946, 94.129, 0.0646},
                              {"ice", 0.05, 306.39, 0.0}};

// UniTire's normalised resultant force of the relative slip phi >= 0: in
// [0, 1) and increasing for every E (the cubic's discriminants are < 0).
double unitire_shape(double phi, double e) noexcept {
  return 1.0 - std::exp(-phi - e * phi * phi - (e * e + 1.0 / 12.0) * phi * phi * phi);
}

double unitire_mu(const UniTireParams& p, double sliding_speed) noexcept {
  return p.mu0 / (1.0 + std::abs(sliding_speed) / p.v0);
}

}  // namespace

void BurckhardtParams::check(const std::string& where) const {
  if (!(c1 * c2 > c3))
    throw ModelError(options::join(where, "c3") + ": must be < c1 c2 = " + format_value(c1 * c2) +
                     " (a positive slope at zero slip), got " + format_value(c3));
}

void TyreOptions::check(const std::string& where) const {
  const bool given = kind == TyreKind::kBurckhardt     ? burckhardt.has_value()
                     : kind == TyreKind::kMagicFormula ? magic_formula.has_value()
                                                       : unitire.has_value();
  const char* table = options::enum_name(kind);
  if (!given)
    throw ModelError(options::join(where, table) + ": missing (kind = " + table + " needs its table)");
}

TyreModel::TyreModel(const TyreOptions& options, const std::string& where) : opt_(options) {
  validate(opt_, where);
  // The peak on [0, 1]: a scan brackets it (a curve may have a plateau),
  // Brent refines it.
  constexpr int kScan = 400;
  int best = 0;
  double best_mu = -1.0;
  for (int i = 0; i <= kScan; ++i) {
    const double m = mu(static_cast<double>(i) / kScan);
    if (m > best_mu) best_mu = m, best = i;
  }
  double s = static_cast<double>(best) / kScan;
  if (best > 0 && best < kScan) {
    const double lo = (best - 1.0) / kScan, hi = (best + 1.0) / kScan;
    brent_minimise([this](double k) noexcept { return -mu(k); }, lo, hi, s);
  }
  peak_slip_ = s;
  peak_mu_ = std::max(mu(s), best_mu);
}

TyreModel TyreModel::burckhardt(const BurckhardtParams& p) {
  TyreOptions o;
  o.kind = TyreKind::kBurckhardt;
  o.burckhardt = p;
  return TyreModel(o);
}

TyreModel TyreModel::magic_formula(const MagicFormulaParams& p) {
  TyreOptions o;
  o.kind = TyreKind::kMagicFormula;
  o.magic_formula = p;
  return TyreModel(o);
}

TyreModel TyreModel::unitire(const UniTireParams& p) {
  TyreOptions o;
  o.kind = TyreKind::kUniTire;
  o.unitire = p;
  return TyreModel(o);
}

std::vector<std::string> TyreModel::road_names() {
  std::vector<std::string> names;
  for (const RoadSet& r : kRoads) names.emplace_back(r.name);
  return names;
}

BurckhardtParams TyreModel::road(const std::string& name, const std::string& where) {
  for (const RoadSet& r : kRoads)
    if (name == r.name) return {r.c1, r.c2, r.c3};
  std::string known;
  for (const RoadSet& r : kRoads) known += (known.empty() ? "" : ", ") + std::string(r.name);
  throw ModelError(where + ": unknown road set '" + name + "'; known: " + known);
}

double TyreModel::resultant_mu(double s) const noexcept {
  if (opt_.kind == TyreKind::kBurckhardt) {
    const BurckhardtParams& p = *opt_.burckhardt;
    const double sc = std::min(s, 1.0);  // the sets are fitted on [0, 1]; beyond, the force stays at mu(1)
    return p.c1 * (1.0 - std::exp(-p.c2 * sc)) - p.c3 * sc;
  }
  const MagicFormulaParams& p = *opt_.magic_formula;
  const double bs = p.b * s;
  // E = 0 (the mu-step case's tyre): the curvature term vanishes exactly, and with it one atan of three.
  const double x = p.e == 0.0 ? bs : bs - p.e * (bs - std::atan(bs));
  return p.d * std::sin(p.c * std::atan(x));
}

double TyreModel::mu(double kappa) const noexcept {
  if (opt_.kind == TyreKind::kUniTire) return forces(kappa, 0.0, 1.0).x();
  return std::copysign(resultant_mu(std::abs(kappa)), kappa);
}

Eigen::Vector2d TyreModel::forces(double kappa, double alpha, double fz, double sliding_speed) const noexcept {
  if (!(fz > 0.0)) return Eigen::Vector2d::Zero();
  const double sy = std::tan(alpha);
  if (opt_.kind == TyreKind::kUniTire) {
    const UniTireParams& p = *opt_.unitire;
    const double mu_s = unitire_mu(p, sliding_speed);
    // sqrt, not hypot (3x slower): |kappa| <= 2 and |tan alpha| < 1e17 keep the squares in range.
    const double px = p.kx * kappa / mu_s, py = p.ky * sy / mu_s, phi = std::sqrt(px * px + py * py);
    // F / phi -> mu F_z as phi -> 0: the linear range, F = F_z (k_x kappa, k_y tan alpha).
    const double per_phi = phi > 1e-9 ? mu_s * unitire_shape(phi, p.ey) / phi : mu_s * (1.0 + (p.ey - 0.5) * phi);
    return fz * per_phi * Eigen::Vector2d(px, py);
  }
  const double s = std::sqrt(kappa * kappa + sy * sy);
  if (s == 0.0) return Eigen::Vector2d::Zero();
  return fz * (resultant_mu(s) / s) * Eigen::Vector2d(kappa, sy);
}

double TyreModel::friction_bound(double sliding_speed) const noexcept {
  switch (opt_.kind) {
    case TyreKind::kUniTire: return unitire_mu(*opt_.unitire, sliding_speed);
    case TyreKind::kMagicFormula: return opt_.magic_formula->d;
    case TyreKind::kBurckhardt: break;
  }
  return peak_mu_;
}

double TyreModel::stiffness() const noexcept {
  switch (opt_.kind) {
    case TyreKind::kUniTire: return opt_.unitire->kx;
    case TyreKind::kMagicFormula: return opt_.magic_formula->b * opt_.magic_formula->c * opt_.magic_formula->d;
    case TyreKind::kBurckhardt: break;
  }
  return opt_.burckhardt->c1 * opt_.burckhardt->c2 - opt_.burckhardt->c3;
}

}  // namespace mobman
