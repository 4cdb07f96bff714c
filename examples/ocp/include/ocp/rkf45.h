// Adaptive Runge-Kutta-Fehlberg 4(5) integration (Fehlberg 1969; Hairer,
// Norsett & Wanner, Solving ODEs I, Table II.5.1), the integrator of the
// lifting study's forward simulations and shooting intervals (lift-model.md
// §7.5: absolute and relative tolerance 1e-8).
#ifndef SINEW_OCP_RKF45_H
#define SINEW_OCP_RKF45_H

#include <rbdl/rbdl_errors.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace sinew {
namespace ocp {

/// The integrator could not meet its tolerance (step size underflow, too many
/// steps) or the right-hand side returned a non-finite derivative.
class IntegrationError : public RigidBodyDynamics::Errors::RBDLError {
 public:
  IntegrationError(std::string text, double failing_time)
      : RBDLError(std::move(text)), time(failing_time) {}
  /// Time (s) at which the integration failed.
  double time;
};

/// Butcher tableau of Fehlberg's 4(5) pair: nodes c, coefficients a, the
/// fifth-order weights b (propagated) and the error weights e = b5 - b4.
struct Fehlberg45 {
  static constexpr double c[6] = {0., 1. / 4., 3. / 8., 12. / 13., 1., 1. / 2.};
  static constexpr double a[6][5] = {{0., 0., 0., 0., 0.},
                                     {1. / 4., 0., 0., 0., 0.},
                                     {3. / 32., 9. / 32., 0., 0., 0.},
                                     {1932. / 2197., -7200. / 2197., 7296. / 2197., 0., 0.},
                                     {439. / 216., -8., 3680. / 513., -845. / 4104., 0.},
                                     {-8. / 27., 2., -3544. / 2565., 1859. / 4104., -11. / 40.}};
  static constexpr double b[6] = {16. / 135.,      0.,        6656. / 12825.,
                                  28561. / 56430., -9. / 50., 2. / 55.};
  static constexpr double e[6] = {1. / 360.,       0.,       -128. / 4275.,
                                  -2197. / 75240., 1. / 50., 2. / 55.};
};

/// Tolerances and limits of integrateRkf45. The error test of a step is
/// max_i |e_i| / (absolute_tolerance + relative_tolerance * max(|x_i|, |x_new_i|)) <= 1.
struct Rkf45Options {
  double absolute_tolerance = 1e-8;
  double relative_tolerance = 1e-8;
  double initial_step = 1e-3;                                 ///< s; clipped to the interval
  double max_step = std::numeric_limits<double>::infinity();  ///< s
  double min_step = 1e-12;   ///< s; smaller accepted steps mean the tolerance cannot be met
  long max_steps = 1000000;  ///< accepted + rejected steps per call
};

/// What one call of integrateRkf45 did.
struct Rkf45Statistics {
  long accepted_steps = 0;
  long rejected_steps = 0;
  long rhs_evaluations = 0;
  double last_step = 0.;  ///< s, size of the last accepted step (a good start for the next call)
};

/// Integrates dx/dt = rhs(t, x) from t0 to t1 (t1 > t0) in place, propagating
/// the fifth-order solution (local extrapolation). `rhs(t, x, xdot)` writes
/// xdot; `observe(t, x)` is called after every accepted step (and at t0).
/// Vector is an Eigen column vector of double. Throws IntegrationError naming the failing time when
/// the tolerance cannot be met or rhs returns a non-finite value.
template <typename Vector, typename Rhs, typename Observer>
Rkf45Statistics integrateRkf45(Rhs&& rhs, double t0, double t1, Vector& x,
                               const Rkf45Options& options, Observer&& observe) {
  using std::fabs;
  if (!(t1 > t0) || !std::isfinite(t0) || !std::isfinite(t1)) {
    std::ostringstream msg;
    msg << "integrateRkf45: expected t1 > t0 (finite), got t0 = " << t0 << " s, t1 = " << t1
        << " s";
    throw RigidBodyDynamics::Errors::RBDLInvalidParameterError(msg.str());
  }
  if (!(options.absolute_tolerance > 0.) || !(options.relative_tolerance >= 0.) ||
      !(options.initial_step > 0.) || !(options.min_step > 0.)) {
    throw RigidBodyDynamics::Errors::RBDLInvalidParameterError(
        "integrateRkf45: tolerances and step sizes must be positive");
  }
  using F = Fehlberg45;
  constexpr double c2 = F::c[1], c3 = F::c[2], c4 = F::c[3], c5 = F::c[4], c6 = F::c[5];
  constexpr double a21 = F::a[1][0];
  constexpr double a31 = F::a[2][0], a32 = F::a[2][1];
  constexpr double a41 = F::a[3][0], a42 = F::a[3][1], a43 = F::a[3][2];
  constexpr double a51 = F::a[4][0], a52 = F::a[4][1], a53 = F::a[4][2], a54 = F::a[4][3];
  constexpr double a61 = F::a[5][0], a62 = F::a[5][1], a63 = F::a[5][2], a64 = F::a[5][3],
                   a65 = F::a[5][4];
  constexpr double b1 = F::b[0], b3 = F::b[2], b4 = F::b[3], b5 = F::b[4], b6 = F::b[5];
  constexpr double e1 = F::e[0], e3 = F::e[2], e4 = F::e[3], e5 = F::e[4], e6 = F::e[5];

  Rkf45Statistics stats;
  const Eigen::Index n = x.size();
  Vector k1(n), k2(n), k3(n), k4(n), k5(n), k6(n), stage(n), x_new(n), error(n);
  auto evaluate = [&](double t, const Vector& state, Vector& derivative) {
    rhs(t, state, derivative);
    ++stats.rhs_evaluations;
    for (Eigen::Index i = 0; i < derivative.size(); ++i)
      if (!std::isfinite(derivative[i])) {
        std::ostringstream msg;
        msg << "integrateRkf45: the right-hand side is not finite at t = " << t << " s (component "
            << i << ")";
        throw IntegrationError(msg.str(), t);
      }
  };

  double t = t0;
  double h = std::min({options.initial_step, options.max_step, t1 - t0});
  observe(t, x);
  evaluate(t, x, k1);
  while (t < t1) {
    if (stats.accepted_steps + stats.rejected_steps >= options.max_steps) {
      std::ostringstream msg;
      msg << "integrateRkf45: more than " << options.max_steps << " steps before t1 = " << t1
          << " s (stopped at t = " << t << " s)";
      throw IntegrationError(msg.str(), t);
    }
    const bool last =
        t + h >= t1 * (1. - 4. * std::numeric_limits<double>::epsilon()) || t + h >= t1;
    if (last) h = t1 - t;
    stage = x + h * a21 * k1;
    evaluate(t + c2 * h, stage, k2);
    stage = x + h * (a31 * k1 + a32 * k2);
    evaluate(t + c3 * h, stage, k3);
    stage = x + h * (a41 * k1 + a42 * k2 + a43 * k3);
    evaluate(t + c4 * h, stage, k4);
    stage = x + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4);
    evaluate(t + c5 * h, stage, k5);
    stage = x + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5);
    evaluate(t + c6 * h, stage, k6);
    x_new = x + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
    error = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6);
    double error_norm = 0.;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double scale = options.absolute_tolerance +
                           options.relative_tolerance * std::max(fabs(x[i]), fabs(x_new[i]));
      const double ratio = fabs(error[i]) / scale;
      if (!(ratio <= error_norm)) error_norm = ratio;  // a NaN propagates and rejects the step
    }
    // Standard step-size controller with safety factor 0.9, growth in [0.2, 5].
    const double factor =
        error_norm == 0. ? 5. : std::min(5., std::max(0.2, 0.9 * std::pow(error_norm, -0.2)));
    if (error_norm <= 1.) {
      t = last ? t1 : t + h;
      x = x_new;
      ++stats.accepted_steps;
      stats.last_step = h;
      observe(t, x);
      if (t >= t1) break;
      evaluate(t, x, k1);
      h = std::min(h * factor, options.max_step);
    } else {
      ++stats.rejected_steps;
      h *= factor;
      if (h < options.min_step ||
          h < 16. * std::numeric_limits<double>::epsilon() * std::max(1., fabs(t))) {
        std::ostringstream msg;
        msg << "integrateRkf45: step size underflow at t = " << t << " s (h = " << h
            << " s): cannot meet absolute tolerance " << options.absolute_tolerance
            << " and relative tolerance " << options.relative_tolerance;
        throw IntegrationError(msg.str(), t);
      }
    }
  }
  return stats;
}

/// integrateRkf45 without an observer.
template <typename Vector, typename Rhs>
Rkf45Statistics integrateRkf45(Rhs&& rhs, double t0, double t1, Vector& x,
                               const Rkf45Options& options = Rkf45Options()) {
  return integrateRkf45(std::forward<Rhs>(rhs), t0, t1, x, options, [](double, const Vector&) {});
}

}  // namespace ocp
}  // namespace sinew

#endif
