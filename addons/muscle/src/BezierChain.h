// Sinew (internal to the muscle add-on): curves built as chains of C2
// quintic Bezier corners through prescribed points and slopes.
#ifndef SINEW_MUSCLE_BEZIER_CHAIN_H
#define SINEW_MUSCLE_BEZIER_CHAIN_H

#include <string>
#include <vector>

#include <rbdl/addons/geometry/SegmentedQuinticBezierToolkit.h>
#include <rbdl/addons/geometry/SmoothSegmentedFunction.h>

namespace RigidBodyDynamics {
namespace Addons {
namespace Muscle {
namespace Internal {

/// A point with a slope, where two corner sections meet.
struct Knot {
  double x, y, dydx;
};

/// Fills `curve` with one corner section per consecutive pair of knots, with
/// the given (scaled) curviness per section, and linear extrapolation from
/// the end knots. With `swap_axes`, the chain is mirrored about y = x: the
/// inverse function of the chain through the same knots.
inline void buildChain(const std::vector<Knot>& knots, const std::vector<double>& curviness,
                       const std::string& name, Geometry::SmoothSegmentedFunction& curve,
                       bool swap_axes = false) {
  const int sections = static_cast<int>(knots.size()) - 1;
  Math::MatrixNd mX(6, sections), mY(6, sections);
  const int cx = swap_axes ? 1 : 0, cy = 1 - cx;
  for (int k = 0; k < sections; ++k) {
    const Math::MatrixNd P =
        Geometry::SegmentedQuinticBezierToolkit::calcQuinticBezierCornerControlPoints(
            knots[k].x, knots[k].y, knots[k].dydx, knots[k + 1].x, knots[k + 1].y,
            knots[k + 1].dydx, curviness[k]);
    mX.col(k) = P.col(cx);
    mY.col(k) = P.col(cy);
  }
  const Knot &a = knots.front(), &b = knots.back();
  if (swap_axes)
    curve.updSmoothSegmentedFunction(mX, mY, a.y, b.y, a.x, b.x, 1. / a.dydx, 1. / b.dydx, name);
  else
    curve.updSmoothSegmentedFunction(mX, mY, a.x, b.x, a.y, b.y, a.dydx, b.dydx, name);
}

}  // namespace Internal
}  // namespace Muscle
}  // namespace Addons
}  // namespace RigidBodyDynamics

#endif
