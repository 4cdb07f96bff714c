// RBDL's predefined geometry functions (Function_<T>::Constant, Linear,
// Polynomial, Sinusoid, Step): values, derivatives against central
// differences, and bad input named.
#include <rbdl/addons/geometry/geometry.h>

#include <cmath>
#include <vector>

#include "test_helpers.h"

using namespace sinew_test;
using namespace RigidBodyDynamics::Addons::Geometry;

namespace {

VectorNd at(double x) {
  return VectorNd::Constant(1, x);
}

/// Central difference of derivative order k - 1 of f at x.
double centralDifference(const Function& f, int order, double x) {
  const double h = 1e-5;
  auto lower = [&](double xx) {
    return order == 1 ? f.calcValue(at(xx))
                      : f.calcDerivative(std::vector<int>(order - 1, 0), at(xx));
  };
  return (lower(x + h) - lower(x - h)) / (2. * h);
}

}  // namespace

TEST(GeometryFunctions, ValuesAsDefined) {
  Function::Constant constant(3.5, 2);
  EXPECT_EQ(constant.calcValue(VectorNd::Zero(2)), 3.5);
  EXPECT_EQ(constant.getArgumentSize(), 2);
  VectorNd c(3);
  c << 2., -1., 0.5;
  Function::Linear linear(c);
  EXPECT_EQ(linear.getArgumentSize(), 2);
  EXPECT_DOUBLE_EQ(linear.calcValue(Vector2d(1., 4.)), -1.5);
  EXPECT_DOUBLE_EQ(linear.calcDerivative({1}, Vector2d(1., 4.)), -1.);
  EXPECT_DOUBLE_EQ(linear.calcDerivative({0, 1}, Vector2d(1., 4.)), 0.);
  Function::Polynomial quadratic(c);
  EXPECT_DOUBLE_EQ(quadratic.calcValue(at(3.)), 2. * 9. - 3. + 0.5);
  EXPECT_DOUBLE_EQ(quadratic.calcDerivative({0, 0}, at(3.)), 4.);
  EXPECT_DOUBLE_EQ(quadratic.calcDerivative({0, 0, 0}, at(3.)), 0.);
  Function::Sinusoid sine(2., 3., 0.25);
  EXPECT_DOUBLE_EQ(sine.calcValue(at(0.5)), 2. * std::sin(1.75));
  EXPECT_NEAR(sine.calcDerivative({0, 0, 0, 0}, at(0.5)), 2. * 81. * std::sin(1.75), 1e-12);
  // A step from 1 to 3 between x = 2 and x = 0 (reversed interval).
  Function::Step step(1., 3., 2., 0.);
  EXPECT_EQ(step.calcValue(at(2.5)), 1.);
  EXPECT_EQ(step.calcValue(at(-1.)), 3.);
  EXPECT_DOUBLE_EQ(step.calcValue(at(1.)), 2.);
  EXPECT_EQ(step.calcDerivative({0}, at(-1.)), 0.);
}

TEST(GeometryFunctions, DerivativesMatchCentralDifferences) {
  VectorNd c(4);
  c << 0.3, -1., 2., 0.5;
  Function::Polynomial cubic(c);
  Function::Sinusoid sine(1.5, 2., -0.4);
  Function::Step step(-1., 2., 0.2, 1.4);
  for (const Function* f : std::vector<const Function*>{&cubic, &sine, &step})
    for (int order = 1; order <= 3; ++order)
      for (double x : {0.35, 0.8, 1.1})
        EXPECT_NEAR(f->calcDerivative(std::vector<int>(order, 0), at(x)),
                    centralDifference(*f, order, x), 1e-5)
            << "order " << order << " at " << x;
}

TEST(GeometryFunctions, BadInputIsNamed) {
  EXPECT_ERROR(Function::Step(0., 1., 1., 1.), Errors::RBDLInvalidParameterError, "Function::Step",
               "x0 != x1");
  Function::Step step(0., 1., 0., 1.);
  EXPECT_ERROR(step.calcDerivative(std::vector<int>(4, 0), at(0.5)),
               Errors::RBDLInvalidParameterError, "Function::Step::calcDerivative", "1 to 3",
               "got 4");
  EXPECT_ERROR(step.calcValue(VectorNd::Zero(2)), Errors::RBDLSizeMismatchError,
               "Function::Step::calcValue", "size 1, got 2");
  VectorNd c(3);
  c << 2., -1., 0.5;
  Function::Linear linear(c);
  EXPECT_ERROR(linear.calcDerivative(std::vector<int>(1, 2), Vector2d(1., 4.)),
               Errors::RBDLInvalidParameterError, "Function::Linear::calcDerivative", "[0, 2)",
               "got 2");
  EXPECT_ERROR(Function::Linear(VectorNd(0)), Errors::RBDLInvalidParameterError, "Function::Linear",
               "got none");
}
