/// @file
/// The abstract function interface of RBDL's geometry add-on (from Simbody's
/// Function_): a scalar function of a vector argument with partial
/// derivatives.
#ifndef RBDL_GEOMETRY_FUNCTION_H
#define RBDL_GEOMETRY_FUNCTION_H

#include <vector>

#include <rbdl/rbdl_math.h>

namespace RigidBodyDynamics {
namespace Addons {
namespace Geometry {

/// A function of a vector argument with values of type T and partial derivatives.
template <class T>
class Function_ {
 public:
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

}  // namespace Geometry
}  // namespace Addons
}  // namespace RigidBodyDynamics

#endif
