// RBDL 3.3 program including only <rbdl/addons/geometry/Function.h>.
#include <rbdl/addons/geometry/Function.h>

#include <iostream>

using namespace RigidBodyDynamics::Math;
using namespace RigidBodyDynamics::Addons::Geometry;

int main() {
  VectorNd x = VectorNd::Constant(1, 2.);
  VectorNd linear(2), cubic(4);
  linear << 3., 1.;         // 3 x + 1
  cubic << 1., 0., 0., 0.;  // x^3
  Function_<double>::Constant constant(5.);
  Function_<double>::Linear line(linear);
  Function_<double>::Polynomial polynomial(cubic);
  Function_<double>::Sinusoid sine(2., 1., 0.);
  Function_<double>::Step step(0., 1., 0., 4.);
  const Function_<double>& f = polynomial;
  std::vector<int> d1(1, 0), d2(2, 0);
  if (constant.calcValue(x) != 5. || line.calcValue(x) != 7. || f.calcValue(x) != 8. ||
      f.calcDerivative(d1, x) != 12. || f.calcDerivative(d2, x) != 12. ||
      std::abs(sine.calcValue(x) - 2. * std::sin(2.)) > 1e-12 ||
      std::abs(step.calcValue(x) - 0.5) > 1e-12 || f.getArgumentSize() != 1 ||
      line.getMaxDerivativeOrder() < 1)
    return 1;
  std::cout << "rbdl/addons/geometry/Function.h: ok" << std::endl;
  return 0;
}
