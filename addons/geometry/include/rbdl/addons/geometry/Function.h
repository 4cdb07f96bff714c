/// @file
/// The abstract function interface of RBDL's geometry add-on (from Simbody's
/// Function_): a scalar function of a vector argument with partial
/// derivatives, and RBDL's predefined subclasses Function_<T>::Constant,
/// Linear, Polynomial, Sinusoid (double only) and Step. Bad arguments (wrong
/// argument sizes, derivative components out of range, a zero-length step)
/// raise Errors::RBDLError subclasses naming the function.
#ifndef RBDL_GEOMETRY_FUNCTION_H
#define RBDL_GEOMETRY_FUNCTION_H

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <rbdl/rbdl_errors.h>
#include <rbdl/rbdl_math.h>

namespace RigidBodyDynamics {
namespace Addons {
namespace Geometry {

/// A function of a vector argument with values of type T and partial derivatives.
template <class T>
class Function_ {
 public:
  class Constant;
  class Linear;
  class Polynomial;
  class Sinusoid;
  class Step;
  virtual ~Function_() {}
  /// Value at x.
  virtual T calcValue(const RigidBodyDynamics::Math::VectorNd& x) const = 0;
  /// Partial derivative with respect to the components listed (one entry per order).
  virtual T calcDerivative(const std::vector<int>& derivComponents,
                           const RigidBodyDynamics::Math::VectorNd& x) const = 0;
  /// Number of entries of the argument x.
  virtual int getArgumentSize() const = 0;
  /// Highest derivative order calcDerivative supports.
  virtual int getMaxDerivativeOrder() const = 0;
};

/// The scalar-valued function interface.
typedef Function_<double> Function;

namespace Internal {
/// Throws RBDLSizeMismatchError unless x has `expected` entries.
inline void checkArgumentSize(const char* function, const RigidBodyDynamics::Math::VectorNd& x,
                              int expected) {
  if (x.size() != expected) {
    std::ostringstream msg;
    msg << function << ": expected an argument of size " << expected << ", got " << x.size();
    throw RigidBodyDynamics::Errors::RBDLSizeMismatchError(msg.str());
  }
}
/// Throws RBDLInvalidParameterError unless every derivative component names an
/// argument entry and at least `min_order` components are given.
inline void checkDerivComponents(const char* function, const std::vector<int>& derivComponents,
                                 int argumentSize, std::size_t min_order) {
  if (derivComponents.size() < min_order) {
    std::ostringstream msg;
    msg << function << ": expected at least " << min_order << " derivative components, got "
        << derivComponents.size();
    throw RigidBodyDynamics::Errors::RBDLInvalidParameterError(msg.str());
  }
  for (int c : derivComponents)
    if (c < 0 || c >= argumentSize) {
      std::ostringstream msg;
      msg << function << ": expected derivative components in [0, " << argumentSize << "), got "
          << c;
      throw RigidBodyDynamics::Errors::RBDLInvalidParameterError(msg.str());
    }
}
}  // namespace Internal

/// f(x) = value for any argument of argumentSize entries; every derivative is 0.
template <class T>
class Function_<T>::Constant : public Function_<T> {
 public:
  /// A constant function of argumentSize arguments (RBDL's default 1).
  explicit Constant(T value, int argumentSize = 1) : argumentSize(argumentSize), value(value) {}
  /// The value; x must have getArgumentSize() entries.
  T calcValue(const RigidBodyDynamics::Math::VectorNd& x) const override {
    Internal::checkArgumentSize("Function::Constant::calcValue", x, argumentSize);
    return value;
  }
  /// 0 for every derivative.
  T calcDerivative(const std::vector<int>& derivComponents,
                   const RigidBodyDynamics::Math::VectorNd& x) const override {
    Internal::checkArgumentSize("Function::Constant::calcDerivative", x, argumentSize);
    Internal::checkDerivComponents("Function::Constant::calcDerivative", derivComponents,
                                   argumentSize, 0);
    return static_cast<T>(0);
  }
  /// The number of arguments given to the constructor.
  int getArgumentSize() const override { return argumentSize; }
  /// Every order is available.
  int getMaxDerivativeOrder() const override { return std::numeric_limits<int>::max(); }

 private:
  const int argumentSize;
  const T value;
};

/// f(x) = sum_i coefficients[i] x[i] + coefficients[n] for n = coefficients.size() - 1
/// arguments.
template <class T>
class Function_<T>::Linear : public Function_<T> {
 public:
  /// coefficients: one per argument, then the constant term (at least one entry).
  explicit Linear(const RigidBodyDynamics::Math::VectorNd& coefficients)
      : coefficients(coefficients) {
    if (coefficients.size() < 1)
      throw RigidBodyDynamics::Errors::RBDLInvalidParameterError(
          "Function::Linear: expected at least the constant coefficient, got none");
  }
  /// The value at x (coefficients.size() - 1 entries).
  T calcValue(const RigidBodyDynamics::Math::VectorNd& x) const override {
    Internal::checkArgumentSize("Function::Linear::calcValue", x, getArgumentSize());
    T value = static_cast<T>(coefficients[x.size()]);
    for (int i = 0; i < x.size(); ++i)
      value += x[i] * coefficients[i];
    return value;
  }
  /// The coefficient of the component for a first derivative, 0 for higher ones.
  T calcDerivative(const std::vector<int>& derivComponents,
                   const RigidBodyDynamics::Math::VectorNd& x) const override {
    Internal::checkArgumentSize("Function::Linear::calcDerivative", x, getArgumentSize());
    Internal::checkDerivComponents("Function::Linear::calcDerivative", derivComponents,
                                   getArgumentSize(), 1);
    if (derivComponents.size() == 1) return static_cast<T>(coefficients[derivComponents[0]]);
    return static_cast<T>(0);
  }
  /// coefficients.size() - 1.
  int getArgumentSize() const override { return static_cast<int>(coefficients.size()) - 1; }
  /// Every order is available.
  int getMaxDerivativeOrder() const override { return std::numeric_limits<int>::max(); }

 private:
  const RigidBodyDynamics::Math::VectorNd coefficients;
};

/// f(x) = c_0 x^n + c_1 x^(n-1) + ... + c_n of one argument, coefficients in order of
/// decreasing powers.
template <class T>
class Function_<T>::Polynomial : public Function_<T> {
 public:
  /// coefficients in order of decreasing powers.
  Polynomial(const RigidBodyDynamics::Math::VectorNd& coefficients) : coefficients(coefficients) {}
  /// The value at x[0] (Horner's scheme).
  T calcValue(const RigidBodyDynamics::Math::VectorNd& x) const override {
    Internal::checkArgumentSize("Function::Polynomial::calcValue", x, 1);
    T value = static_cast<T>(0);
    for (int i = 0; i < coefficients.size(); ++i)
      value = value * x[0] + coefficients[i];
    return value;
  }
  /// The derivative of order derivComponents.size() at x[0].
  T calcDerivative(const std::vector<int>& derivComponents,
                   const RigidBodyDynamics::Math::VectorNd& x) const override {
    Internal::checkArgumentSize("Function::Polynomial::calcDerivative", x, 1);
    Internal::checkDerivComponents("Function::Polynomial::calcDerivative", derivComponents, 1, 1);
    const int order = static_cast<int>(derivComponents.size());
    const int degree = static_cast<int>(coefficients.size()) - 1;
    T value = static_cast<T>(0);
    for (int i = 0; i <= degree - order; ++i) {
      T coefficient = static_cast<T>(coefficients[i]);
      for (int j = 0; j < order; ++j)
        coefficient *= degree - i - j;  // d^k/dx^k x^p
      value = value * x[0] + coefficient;
    }
    return value;
  }
  /// One argument.
  int getArgumentSize() const override { return 1; }
  /// Every order is available.
  int getMaxDerivativeOrder() const override { return std::numeric_limits<int>::max(); }

 private:
  const RigidBodyDynamics::Math::VectorNd coefficients;
};

/// f(x) = amplitude sin(frequency x[0] + phase) (frequency in rad per unit of x, phase
/// in rad); defined for double values only, as in RBDL.
template <>
class Function_<double>::Sinusoid : public Function_<double> {
 public:
  /// a sin(w x + p).
  Sinusoid(double amplitude, double frequency, double phase = 0)
      : a(amplitude), w(frequency), p(phase) {}
  /// Sets a.
  void setAmplitude(double amplitude) { a = amplitude; }
  /// Sets w (rad per unit of x).
  void setFrequency(double frequency) { w = frequency; }
  /// Sets p (rad).
  void setPhase(double phase) { p = phase; }
  /// a.
  double getAmplitude() const { return a; }
  /// w (rad per unit of x).
  double getFrequency() const { return w; }
  /// p (rad).
  double getPhase() const { return p; }
  /// The value at x[0].
  double calcValue(const RigidBodyDynamics::Math::VectorNd& x) const override {
    Internal::checkArgumentSize("Function::Sinusoid::calcValue", x, 1);
    return a * std::sin(w * x[0] + p);
  }
  /// The derivative of order n = derivComponents.size(): a w^n sin(w x + p + n pi / 2).
  double calcDerivative(const std::vector<int>& derivComponents,
                        const RigidBodyDynamics::Math::VectorNd& x) const override {
    Internal::checkArgumentSize("Function::Sinusoid::calcDerivative", x, 1);
    Internal::checkDerivComponents("Function::Sinusoid::calcDerivative", derivComponents, 1, 0);
    const int order = static_cast<int>(derivComponents.size());
    const double angle = w * x[0] + p;
    // sin and cos by the order's quarter turns, so that no rounding of n pi / 2 enters.
    const double sc = (order % 2) ? std::cos(angle) : std::sin(angle);
    const double sign = ((order / 2) % 2) ? -1. : 1.;
    return sign * a * std::pow(w, order) * sc;
  }
  /// One argument.
  int getArgumentSize() const override { return 1; }
  /// Every order is available.
  int getMaxDerivativeOrder() const override { return std::numeric_limits<int>::max(); }

 private:
  double a, w, p;
};

/// A smooth step from y0 (for x at or before x0) to y1 (at or beyond x1):
/// y0 + (3 u^2 - 2 u^3) (y1 - y0) with u = (x - x0) / (x1 - x0) in between, so that
/// y' = y'' = 0 at both ends; x0 > x1 is allowed. Derivatives of orders 1 to 3.
template <class T>
class Function_<T>::Step : public Function_<T> {
 public:
  /// Throws RBDLInvalidParameterError for x0 == x1 or non-finite ends.
  Step(const T& y0, const T& y1, double x0, double x1)
      : m_y0(y0), m_y1(y1), m_yr(y1 - y0), m_zero(0. * y0), m_x0(x0), m_x1(x1) {
    if (!(x0 != x1) || !std::isfinite(x0) || !std::isfinite(x1)) {
      std::ostringstream msg;
      msg << "Function::Step: expected a switching interval x0 != x1 with finite ends, got x0 = "
          << x0 << ", x1 = " << x1;
      throw RigidBodyDynamics::Errors::RBDLInvalidParameterError(msg.str());
    }
  }
  /// The value at x[0].
  T calcValue(const RigidBodyDynamics::Math::VectorNd& x) const override {
    Internal::checkArgumentSize("Function::Step::calcValue", x, 1);
    const double u = (x[0] - m_x0) / (m_x1 - m_x0);
    if (u <= 0.) return m_y0;
    if (u >= 1.) return m_y1;
    return m_y0 + (u * u * (3. - 2. * u)) * m_yr;
  }
  /// The derivative of order 1, 2 or 3 (derivComponents.size()) at x[0]; 0 outside
  /// the switching interval.
  T calcDerivative(const std::vector<int>& derivComponents,
                   const RigidBodyDynamics::Math::VectorNd& x) const override {
    Internal::checkArgumentSize("Function::Step::calcDerivative", x, 1);
    Internal::checkDerivComponents("Function::Step::calcDerivative", derivComponents, 1, 1);
    const int order = static_cast<int>(derivComponents.size());
    if (order > 3) {
      std::ostringstream msg;
      msg << "Function::Step::calcDerivative: expected a derivative order of 1 to 3, got " << order;
      throw RigidBodyDynamics::Errors::RBDLInvalidParameterError(msg.str());
    }
    const double du = 1. / (m_x1 - m_x0), u = (x[0] - m_x0) * du;
    if (u <= 0. || u >= 1.) return m_zero;
    if (order == 1) return (6. * u * (1. - u) * du) * m_yr;
    if (order == 2) return (6. * (1. - 2. * u) * du * du) * m_yr;
    return (-12. * du * du * du) * m_yr;
  }
  /// One argument.
  int getArgumentSize() const override { return 1; }
  /// Orders 1 to 3.
  int getMaxDerivativeOrder() const override { return 3; }

 private:
  const T m_y0, m_y1, m_yr, m_zero;
  const double m_x0, m_x1;
};

}  // namespace Geometry
}  // namespace Addons
}  // namespace RigidBodyDynamics

#endif
