/// @file
/// Quintic Bezier sections (RBDL 3.3 geometry add-on). A section has six
/// control points P0..P5 in (x, y); curves are chains of sections joined with
/// equal slope and zero curvature, so they are C2 (lift-model spec §5.3).
#ifndef RBDL_SEGMENTEDQUINTICBEZIERTOOLKIT_H
#define RBDL_SEGMENTEDQUINTICBEZIERTOOLKIT_H

#include <vector>

#include <rbdl/rbdl_config.h>
#include <rbdl/rbdl_math.h>

namespace RigidBodyDynamics {
namespace Addons {
namespace Geometry {

/// Static functions on quintic Bezier sections (values, derivatives, corner
/// control points); used by SmoothSegmentedFunction.
class RBDL_ADDON_DLLAPI SegmentedQuinticBezierToolkit {
 public:
  /// Maps a user curviness in [0, 1] to the control-point fraction 0.1 + 0.8 c.
  static double scaleCurviness(double curviness);

  /// The u in [0, 1] with B_x(u) = ax for the six x control points
  /// bezierPtsX (monotone in u); |B_x(u) - ax| <= tol or RBDLError.
  static double calcU(double ax, const RigidBodyDynamics::Math::VectorNd& bezierPtsX, double tol,
                      int maxIter);

  /// The section of a 6 x n control-point matrix whose x range contains x;
  /// RBDLInvalidParameterError when x is in no section.
  static int calcIndex(double x, const RigidBodyDynamics::Math::MatrixNd& bezierPtsX);
  /// The section (six x control points each) whose x range contains x.
  static int calcIndex(double x, const std::vector<RigidBodyDynamics::Math::VectorNd>& bezierPtsX);

  /// B(u) of one coordinate (six control points).
  static double calcQuinticBezierCurveVal(double u, const RigidBodyDynamics::Math::VectorNd& pts);
  /// d^order B / du^order (order >= 1; zero for order > 5).
  static double calcQuinticBezierCurveDerivU(double u, const RigidBodyDynamics::Math::VectorNd& pts,
                                             int order);
  /// d^order y / dx^order of the section at u (order 1 to 6).
  static double calcQuinticBezierCurveDerivDYDX(double u,
                                                const RigidBodyDynamics::Math::VectorNd& xpts,
                                                const RigidBodyDynamics::Math::VectorNd& ypts,
                                                int order);

  /// Control points (6 x 2: x, y) of a corner from (x0, y0) with slope
  /// dydx0 to (x1, y1) with slope dydx1, zero curvature at both ends;
  /// curviness in [0, 1] (already scaled). RBDLInvalidParameterError when
  /// the tangents do not form a corner between the two points.
  static RigidBodyDynamics::Math::MatrixNd calcQuinticBezierCornerControlPoints(
      double x0, double y0, double dydx0, double x1, double y1, double dydx1, double curviness);
};

}  // namespace Geometry
}  // namespace Addons
}  // namespace RigidBodyDynamics

#endif
