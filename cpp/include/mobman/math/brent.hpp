#pragma once
// Brent's minimisation of a function of one variable on [a, b] (golden
// section with parabolic steps; Brent, "Algorithms for Minimization without
// Derivatives", 1973, ch. 5, as in Numerical Recipes' brent): the minimiser
// goes to x_out, the minimum is returned. Absolute tolerance 1e-10 in x, at
// most 100 iterations. noexcept and allocation-free (f is called in place).
#include <cmath>

namespace mobman {

template <class F>
double brent_minimise(F&& f, double a, double b, double& x_out) noexcept {
  constexpr double cg = 0.3819660112501051, tol = 1e-10;
  double x = a + cg * (b - a), w = x, v = x, fx = f(x), fw = fx, fv = fx, d = 0.0, e = 0.0;
  for (int it = 0; it < 100; ++it) {
    const double m = 0.5 * (a + b), tol1 = tol, tol2 = 2.0 * tol1;
    if (std::abs(x - m) <= tol2 - 0.5 * (b - a)) break;
    bool golden = true;
    if (std::abs(e) > tol1) {
      const double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p; else q = -q;
      const double etemp = e;
      e = d;
      if (std::abs(p) < std::abs(0.5 * q * etemp) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = x < m ? tol1 : -tol1;
        golden = false;
      }
    }
    if (golden) {
      e = x < m ? b - x : a - x;
      d = cg * e;
    }
    const double u = x + (std::abs(d) >= tol1 ? d : (d > 0.0 ? tol1 : -tol1));
    const double fu = f(u);
    if (fu <= fx) {
      (u < x ? b : a) = x;
      v = w; fv = fw; w = x; fw = fx; x = u; fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w; fv = fw; w = u; fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u; fv = fu;
      }
    }
  }
  x_out = x;
  return fx;
}

}  // namespace mobman
