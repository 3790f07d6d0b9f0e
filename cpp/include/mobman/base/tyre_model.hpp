#pragma once
// Tyre-road friction models behind one interface (docs/traction.md, with the
// equations and their sources): F = F_z mu(slip), odd in the slip, bounded
// by the model's friction coefficient times F_z.
//   kBurckhardt    mu(s) = c1 (1 - exp(-c2 s)) - c3 s (Burckhardt 1993; road
//                  sets of Kiencke & Nielsen, Automotive Control Systems, 7.1)
//   kMagicFormula  mu(s) = D sin(C atan(B s - E (B s - atan(B s)))) (Pacejka)
//   kUniTire       the seed's symbols (mu_0, V_0, k_x, k_y, E_y): UniTire's
//                  normalised force 1 - exp(-phi - E phi^2 - (E^2 + 1/12) phi^3)
//                  of the relative slip phi = k s / mu (Guo & Lu, VSD 45, 2007),
//                  mu = mu_0 / (1 + V_s / V_0) falling with the sliding speed.
// Combined slip: Burckhardt and the Magic Formula act on the resultant slip
// s = |(kappa, tan alpha)| in the slip's direction (isotropic, Kiencke &
// Nielsen 7.1); UniTire on phi = |(k_x kappa, k_y tan alpha)| / mu in phi's
// direction. Pure longitudinal slip (alpha = 0) gives F_y = 0 exactly.
// Construction validates (ModelError naming the key); evaluation is noexcept
// and allocation-free.
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "mobman/options.hpp"

namespace mobman {

enum class TyreKind { kBurckhardt, kMagicFormula, kUniTire };

struct BurckhardtParams {
  double c1 = kUnset, c2 = kUnset, c3 = kUnset;
  static auto fields() {
    using S = BurckhardtParams;
    using namespace options;
    return std::make_tuple(option("c1", &S::c1, positive(), "maximum of the exponential part [-]"),
                           option("c2", &S::c2, positive(), "shape [-]"),
                           option("c3", &S::c3, non_negative(), "linear fall beyond the peak [-]"));
  }
  // The slope at zero c1 c2 - c3 > 0.
  void check(const std::string& where) const;
};

struct MagicFormulaParams {
  double b = kUnset, c = kUnset, d = kUnset, e = kUnset;
  static auto fields() {
    using S = MagicFormulaParams;
    using namespace options;
    return std::make_tuple(
        option("b", &S::b, positive(), "stiffness factor B [-]"),
        option("c", &S::c, open_between(0.0, 2.0), "shape factor C (C < 2 keeps the force >= 0 on the slip's side)"),
        option("d", &S::d, positive(), "peak factor D = the peak friction coefficient [-]"),
        option("e", &S::e, Domain{-std::numeric_limits<double>::infinity(), 1.0, false, false}, "curvature factor E (E <= 1: the curve is single-valued)"));
  }
};

struct UniTireParams {
  double mu0 = kUnset;  // mu_0: static friction coefficient [-]
  double v0 = kUnset;   // V_0: speed constant of the friction's fall [m/s]
  double kx = kUnset;   // k_x: relative longitudinal stiffness (slip stiffness / F_z) [-]
  double ky = kUnset;   // k_y: relative lateral stiffness [1/rad]
  double ey = kUnset;   // E_y: force characteristic (curvature) [-]
  static auto fields() {
    using S = UniTireParams;
    using namespace options;
    return std::make_tuple(option("mu0", &S::mu0, positive(), "mu_0, static friction coefficient [-]"),
                           option("v0", &S::v0, positive(), "V_0, speed constant of mu's fall [m/s]"),
                           option("kx", &S::kx, positive(), "k_x, relative longitudinal stiffness [-]"),
                           option("ky", &S::ky, positive(), "k_y, relative lateral stiffness [1/rad]"),
                           option("ey", &S::ey, between(-1.0, 1.0), "E_y, force characteristic [-]"));
  }
};

// A tyre as a configuration gives it: the kind and that kind's table.
struct TyreOptions {
  TyreKind kind = TyreKind::kBurckhardt;
  std::optional<BurckhardtParams> burckhardt;
  std::optional<MagicFormulaParams> magic_formula;
  std::optional<UniTireParams> unitire;
  static auto fields() {
    using S = TyreOptions;
    using namespace options;
    return std::make_tuple(option("kind", &S::kind, "the friction model"),
                           option("burckhardt", &S::burckhardt, "Burckhardt's coefficients (kind = burckhardt)"),
                           option("magic_formula", &S::magic_formula, "Pacejka's B, C, D, E (kind = magic_formula)"),
                           option("unitire", &S::unitire, "UniTire's parameters (kind = unitire)"));
  }
  // The kind's table is given.
  void check(const std::string& where) const;
};

class TyreModel {
 public:
  // Validates (ModelError naming where.<key>).
  explicit TyreModel(const TyreOptions& options, const std::string& where = "tyre");
  static TyreModel burckhardt(const BurckhardtParams& p);
  static TyreModel magic_formula(const MagicFormulaParams& p);
  static TyreModel unitire(const UniTireParams& p);
  // A published road set: dry_asphalt, wet_asphalt, concrete, snow, ice
  // (ModelError naming `where` and the names otherwise).
  static BurckhardtParams road(const std::string& name, const std::string& where = "road");
  static std::vector<std::string> road_names();

  const TyreOptions& options() const noexcept { return opt_; }
  TyreKind kind() const noexcept { return opt_.kind; }

  // Pure longitudinal friction coefficient at slip ratio kappa (odd in kappa).
  double mu(double kappa) const noexcept;
  // Combined-slip forces [F_x, F_y] [N] at slip ratio kappa, slip angle
  // alpha [rad] and normal load fz [N] (<= 0: none); the sliding speed [m/s]
  // lowers UniTire's mu, the other models ignore it.
  Eigen::Vector2d forces(double kappa, double alpha, double fz, double sliding_speed = 0.0) const noexcept;
  // The bound |F| <= friction_bound(V_s) F_z of forces().
  double friction_bound(double sliding_speed = 0.0) const noexcept;
  // d mu / d kappa at kappa = 0 (the relative slip stiffness).
  double stiffness() const noexcept;
  // The maximum of mu(kappa) over kappa in [0, 1] and where it is (kappa = 1
  // when mu only rises there, as Burckhardt's ice set and UniTire at rest do).
  double peak_slip() const noexcept { return peak_slip_; }
  double peak_mu() const noexcept { return peak_mu_; }

 private:
  // mu of the resultant slip s >= 0 (Burckhardt, Magic Formula).
  double resultant_mu(double s) const noexcept;

  TyreOptions opt_;
  double peak_slip_ = 0.0, peak_mu_ = 0.0;
};

}  // namespace mobman

namespace mobman::options {
template <>
struct EnumNames<TyreKind> {
  static constexpr std::pair<TyreKind, const char*> values[] = {{TyreKind::kBurckhardt, "burckhardt"},
                                                                {TyreKind::kMagicFormula, "magic_formula"},
                                                                {TyreKind::kUniTire, "unitire"}};
};
}  // namespace mobman::options
