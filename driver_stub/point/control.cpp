#include "driver_stub/point/control.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/roots.hpp"

namespace ver::point {

namespace {

constexpr int kMaxBacktracks = 30;
constexpr double kMaxExpansion = 4.0;  // a secant step is at most this many times the last one

/// A step at a trial value of the solved rate, with its residual (NaN when the step failed).
struct Trial {
  double x = 0.0;
  double f = std::numeric_limits<double>::quiet_NaN();
  StepResult step;
  bool ok() const { return step.ok() && std::isfinite(f); }
};

class RateSolve {
 public:
  RateSolve(const Model& model, const PointState& n, PathKind kind, double d, double p_target,
            double dt)
      : model_(model), n_(n), kind_(kind), d_(d), p_target_(p_target), dt_(dt) {}

  Trial eval(double x) {
    ++evaluations_;
    Trial t;
    t.x = x;
    const Sym6 D = kind_ == PathKind::kUniaxialStress ? Sym6{d_, x, x, 0.0, 0.0, 0.0}
                                                      : Sym6{x, x, x, 0.0, 0.0, 0.0};
    t.step = advance(model_, n_, D, dt_);
    if (t.step.ok()) {
      const PointState& s = t.step.next;
      t.f = kind_ == PathKind::kUniaxialStress ? s.s[1] - s.eos.mix.p : s.eos.mix.p - p_target_;
    }
    return t;
  }

  StepResult solve() {
    const double sigma11 = n_.s[0] - n_.eos.mix.p;
    const double scale =
        std::max({std::abs(sigma11), std::abs(n_.eos.mix.p), model_.p_ambient,
                  kind_ == PathKind::kConstantPressure ? std::abs(p_target_) : 0.0});
    f_tol_ = model_.solve.stress_tolerance * scale;
    cap_ = model_.solve.stress_max_iterations;
    // first guess: the last step's lateral ratio (uniaxial stress) or volumetric rate
    double x0 = 0.0;
    if (kind_ == PathKind::kUniaxialStress) {
      const double ratio = n_.D[0] != 0.0 ? n_.D[1] / n_.D[0] : -model_.poisson;
      x0 = ratio * d_;
    } else {
      x0 = (n_.D[0] + n_.D[1] + n_.D[2]) / 3.0;
    }
    // sigma22 rises with the lateral rate, p falls with the volumetric rate: about 1.5 M dt
    const double stiffness = 1.5 * std::max(n_.modulus, model_.p_ambient) * dt_;
    const double slope = kind_ == PathKind::kUniaxialStress ? stiffness : -stiffness;

    Trial t0 = eval(x0);
    if (!t0.ok() && x0 != 0.0) t0 = eval(0.0);
    if (!t0.ok()) return done(t0, "the first trial step failed");
    if (std::abs(t0.f) <= f_tol_) return done(t0, "");
    Trial t1 = towards(t0, t0.x - t0.f / slope);
    while (evaluations_ < cap_) {
      if (!t1.ok()) return done(t1, "a trial step failed");
      if (std::abs(t1.f) <= f_tol_) return done(t1, "");
      if ((t0.f > 0.0) != (t1.f > 0.0)) return bracketed(t0, t1);
      const double secant = (t1.f - t0.f) / (t1.x - t0.x);
      const double last = t1.x - t0.x;
      double x2 = 0.0;
      if (std::isfinite(secant) && secant != 0.0 && (secant > 0.0) == (slope > 0.0)) {
        x2 = t1.x - t1.f / secant;
        const double limit = kMaxExpansion * std::abs(last);
        x2 = std::clamp(x2, t1.x - limit, t1.x + limit);
      } else {
        x2 = t1.x - t1.f / slope;  // the secant has the wrong sign: use the stiffness estimate
      }
      if (std::abs(t1.f) < std::abs(t0.f)) t0 = t1;
      t1 = towards(t0, x2);
    }
    return done(t1, "iteration cap reached before the root was bracketed");
  }

 private:
  /// A trial at x, halved back towards `from` while the step fails.
  Trial towards(const Trial& from, double x) {
    Trial t = eval(x);
    for (int back = 0; !t.ok() && back < kMaxBacktracks && evaluations_ < cap_; ++back) {
      x = from.x + 0.5 * (x - from.x);
      t = eval(x);
    }
    return t;
  }

  StepResult bracketed(const Trial& a, const Trial& b) {
    Trial last = b;
    const auto f = [&](double x) {
      last = eval(x);
      return last.ok() ? last.f : std::numeric_limits<double>::quiet_NaN();
    };
    const double x_tol = 4.0 * std::numeric_limits<double>::epsilon() *
                         std::max({std::abs(a.x), std::abs(b.x), std::abs(d_)});
    const RootResult r =
        brent(f, a.x, b.x, a.f, b.f, x_tol, f_tol_, std::max(1, cap_ - evaluations_));
    if (r.converged && last.x != r.x) last = r.x == a.x ? a : eval(r.x);
    return done(last, r.converged ? "" : "iteration cap reached in the bracket");
  }

  StepResult done(const Trial& t, std::string_view failure) {
    StepResult r = t.step;
    r.control_iterations = evaluations_;
    if (!failure.empty() && r.ok()) {
      r.status = StepStatus::kControlNoConvergence;
      r.message = fmt::format("{} solve: {} ({} steps, residual {} GPa, tolerance {} GPa)",
                              kind_ == PathKind::kUniaxialStress ? "lateral-stress" : "pressure",
                              failure, evaluations_, t.f, f_tol_);
    } else if (!r.ok() && r.message.empty()) {
      r.message = std::string(failure);
    }
    return r;
  }

  const Model& model_;
  const PointState& n_;
  PathKind kind_;
  double d_, p_target_, dt_;
  double f_tol_ = 0.0;
  int cap_ = 0;
  int evaluations_ = 0;
};

}  // namespace

StepResult controlled_step(const Model& model, const PointState& n, PathKind kind, double d,
                           double p_target, double dt) {
  switch (kind) {
    case PathKind::kUniaxialStrain:
      return advance(model, n, Sym6{d, 0.0, 0.0, 0.0, 0.0, 0.0}, dt);
    case PathKind::kHydrostatic:
      return advance(model, n, Sym6{d, d, d, 0.0, 0.0, 0.0}, dt);
    case PathKind::kUniaxialStress:
    case PathKind::kConstantPressure:
      return RateSolve(model, n, kind, d, p_target, dt).solve();
  }
  return {};
}

}  // namespace ver::point
