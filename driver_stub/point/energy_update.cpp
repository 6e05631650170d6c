#include "driver_stub/point/energy_update.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ver::point {

namespace {

constexpr int kMaxBacktracks = 40;

}  // namespace

bool usable(eos::EosStatus status) {
  return status == eos::EosStatus::kOk || status == eos::EosStatus::kImaginarySoundSpeed;
}

EnergySolve solve_energy(const eos::MixtureConstants& k, double rho, const eos::MixtureIsv& isv,
                         double a, double b, double e_guess, double tolerance, int max_iterations,
                         const eos::SolverOptions& eos_options) {
  EnergySolve out;
  const auto eval = [&](double e) {
    ++out.iterations;
    return eos::energy_form(k, rho, e, isv, eos_options);
  };
  double e = e_guess;
  eos::MixturePoint pt = eval(e);
  if (!usable(pt.status)) {  // the guess may sit below the cold curve: start from e = a instead
    e = a;
    pt = eval(e);
  }
  if (!usable(pt.status)) {
    out.point = pt;
    return out;
  }
  constexpr double eps = std::numeric_limits<double>::epsilon();
  while (out.iterations < max_iterations) {
    const double r = e - a + b * pt.mix.p;
    const double dpde = pt.mix.de_dT_rho != 0.0 ? pt.mix.dp_dT_rho / pt.mix.de_dT_rho : 0.0;
    double slope = 1.0 + b * dpde;
    if (!std::isfinite(slope) || slope <= 0.0) slope = 1.0;  // fall back to the plain fixed point
    double de = -r / slope;
    const double scale = std::max(
        {std::abs(e), std::abs(a), std::abs(b * pt.mix.p), std::numeric_limits<double>::min()});
    if (std::abs(de) <= tolerance * scale || std::abs(de) <= 4.0 * eps * scale) {
      out.point = pt;
      out.e = e;
      out.converged = true;
      return out;
    }
    eos::MixturePoint trial = eval(e + de);
    for (int back = 0; !usable(trial.status) && back < kMaxBacktracks; ++back) {
      if (out.iterations >= max_iterations) break;
      de *= 0.5;
      trial = eval(e + de);
    }
    if (!usable(trial.status)) {
      out.point = trial;
      return out;
    }
    e += de;
    pt = trial;
  }
  out.point = pt;
  out.e = e;
  return out;
}

}  // namespace ver::point
