// Geometry and torque-muscle curves: the reference values of lift-model.md
// Appendix D, C2 continuity at every knot, derivatives against finite
// differences, inverse values, and bad input.
#include "error_message.h"
#include <gtest/gtest.h>
#include <rbdl/addons/muscle/Millard2016TorqueMuscle.h>
#include <rbdl/addons/muscle/TorqueMuscleFunctionFactory.h>
#include <rbdl/rbdl_errors.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;
using namespace RigidBodyDynamics::Addons::Geometry;
using RigidBodyDynamics::Addons::Muscle::TorqueMuscleFunctionFactory;

namespace {

typedef TorqueMuscleFunctionFactory Factory;

/// Gymnast rows used below: theta*, sigma, fEcc, fHalf, thetaP0, thetaP1.
struct Row {
  double thetaA, sigma, fEcc, fHalf, thetaP0, thetaP1;
};
const Row kHipExtension{1.06465, 1.05941, 1.1, 0.163849, 0.79158, 1.5708};
const Row kHipFlexion{0.733038, 1.21999, 1.11905, 0.25, -0.0888019, -0.515207};
const Row kKneeExtension{0.942478, 0.509636, 1.13292, 0.115304, 2.00713, 2.70526};
const Row kKneeFlexion{1.02974, 1.11003, 1.12, 0.19746, 0, -0.174533};
const Row kAnkleExtension{0.408, 0.660752, 1.159, 0.410591, 0.0292126, 0.785398};
const Row kLumbarExtension{1.5506, 1.14543, 1.1, 0.150907, 0.306223, 1.35342};
const Row kLumbarFlexion{0, 6.28319, 1.1, 0.150907, 0, -0.785398};
const Row kElbowFlexion{0.33, 3.62155, 1.37223, 0.189909, 0, -0.174533};
const Row kWristRadialDeviation{-1.14319, 2.56082, 1.31466, 0.2092, 0.349066, 0.872665};

SmoothSegmentedFunction active(const Row& r) {
  SmoothSegmentedFunction f;
  Factory::createGaussianShapedActiveTorqueAngleCurve(r.thetaA, r.sigma, "tA", f);
  return f;
}
SmoothSegmentedFunction passive(const Row& r) {
  SmoothSegmentedFunction f;
  Factory::createPassiveTorqueAngleCurve(r.thetaP0, r.thetaP1, "tP", f);
  return f;
}
SmoothSegmentedFunction velocity(const Row& r) {
  SmoothSegmentedFunction f;
  Factory::createTorqueVelocityCurve(r.fEcc, r.fHalf, "tV", f);
  return f;
}

void expectValues(const SmoothSegmentedFunction& f, const std::vector<double>& x,
                  const std::vector<double>& y, const std::string& what) {
  for (size_t k = 0; k < x.size(); ++k)
    EXPECT_NEAR(f.calcValue(x[k]), y[k], 1e-5) << what << " at " << x[k];
}

TEST(AppendixD, NormalisedCurveValues) {
  expectValues(active(kHipExtension), {-1.0, 0, 0.5, 1.0, 1.5, 2.0, 3.0},
               {0.160512, 0.603531, 0.871027, 0.999632, 0.924689, 0.677327, 0.197691},
               "hip ext fA");
  expectValues(passive(kHipExtension), {1.0, 1.5, 2.0, 2.5},
               {0.016006, 0.625416, 3.533713, 6.485383}, "hip ext fPE");
  expectValues(velocity(kHipExtension), {-1.2, -0.5, -0.1, 0, 0.1, 0.5, 0.9, 1.0},
               {1.1, 1.099405, 1.083919, 1, 0.629188, 0.161580, 0.021309, 0}, "hip ext fV");
  expectValues(passive(kHipFlexion), {-1.5, -1.0, -0.5, 0}, {11.623812, 6.229881, 0.838827, 0},
               "hip flex fPE");
  expectValues(active(kKneeExtension), {0, 0.5, 1.0, 1.5, 2.0},
               {0.190423, 0.686124, 0.997582, 0.549688, 0.127508}, "knee ext fA");
  expectValues(passive(kKneeExtension), {2.5, 3.0}, {0.226252, 2.942051}, "knee ext fPE");
  expectValues(velocity(kAnkleExtension), {-0.5, -0.1, 0.1, 0.5, 0.9},
               {1.157574, 1.108111, 0.860916, 0.411083, 0.071841}, "ankle ext fV");
  expectValues(active(kLumbarExtension), {0, 0.5, 1.0, 1.5, 2.0},
               {0.400608, 0.656667, 0.895239, 0.999864, 0.931925}, "lumbar ext fA");
  expectValues(passive(kLumbarExtension), {0.5, 1.0, 1.5, 2.0},
               {0.008432, 0.181775, 1.643879, 3.840218}, "lumbar ext fPE");
  expectValues(velocity(kLumbarExtension), {-0.5, -0.1, 0.1, 0.5, 0.9},
               {1.099409, 1.084129, 0.607018, 0.148584, 0.019365}, "lumbar fV");
  expectValues(active(kLumbarFlexion), {0.5, 1.0, 2.0, 3.0},
               {0.999167, 0.993299, 0.957789, 0.896677}, "lumbar flex fA");
  const SmoothSegmentedFunction elbow = passive(kElbowFlexion);
  expectValues(elbow, {-1.5, -1.0, -0.5}, {35.934071, 22.756047, 9.578024}, "elbow flex fPE");
  expectValues(passive(kKneeFlexion), {-1.5, -1.0, -0.5}, {35.934071, 22.756047, 9.578024},
               "knee flex fPE");
  expectValues(passive(kWristRadialDeviation), {0.5, 1.0, 1.5}, {0.018620, 2.118682, 6.511357},
               "wrist radial fPE");
  // Domains (outside them the curves continue linearly).
  const VectorNd hipA = active(kHipExtension).getCurveDomain();
  EXPECT_NEAR(hipA[0], -2.87309, 1e-5);
  EXPECT_NEAR(hipA[1], 5.00239, 1e-5);
  const VectorNd hipP = passive(kHipExtension).getCurveDomain();
  EXPECT_NEAR(hipP[0], 0.79158, 1e-5);
  EXPECT_NEAR(hipP[1], 1.5708, 1e-5);
  const VectorNd lumbarA = active(kLumbarExtension).getCurveDomain();
  EXPECT_NEAR(lumbarA[0], -2.70687, 1e-5);
  EXPECT_NEAR(lumbarA[1], 5.80807, 1e-5);
  const VectorNd v = velocity(kHipExtension).getCurveDomain();
  EXPECT_NEAR(v[0], -1., 1e-15);
  EXPECT_NEAR(v[1], 1., 1e-15);
}

TEST(CurveProperties, ShapesAndLimits) {
  const Row rows[] = {kHipExtension,  kHipFlexion,     kKneeExtension,
                      kKneeFlexion,   kAnkleExtension, kLumbarExtension,
                      kLumbarFlexion, kElbowFlexion,   kWristRadialDeviation};
  for (const Row& r : rows) {
    const SmoothSegmentedFunction fA = active(r), fV = velocity(r), fP = passive(r);
    EXPECT_NEAR(fA.calcValue(r.thetaA), 1.0, 1e-12);
    EXPECT_NEAR(fA.calcDerivative(r.thetaA, 1), 0.0, 1e-10);
    EXPECT_NEAR(fV.calcValue(0.), 1.0, 1e-12);
    EXPECT_NEAR(fV.calcValue(1.), 0.0, 1e-12);
    EXPECT_NEAR(fV.calcValue(-1.), r.fEcc, 1e-12);
    // The concentric side is a corner fitted to Hill's hyperbola through fHalf.
    EXPECT_NEAR(fV.calcValue(0.5), r.fHalf, 5e-3);
    // f_PE: zero on its slack side, monotone towards theta_P1.
    const double direction = r.thetaP1 > r.thetaP0 ? 1. : -1.;
    EXPECT_NEAR(fP.calcValue(r.thetaP0 - direction * 0.5), 0.0, 1e-15);
    EXPECT_NEAR(fP.calcValue(r.thetaP1), 1.0, 1e-12);
    double previous = -1.;
    for (int k = -10; k <= 30; ++k) {
      const double theta = r.thetaP0 + direction * k * 0.05 * std::fabs(r.thetaP1 - r.thetaP0);
      const double value = fP.calcValue(theta);
      EXPECT_GE(value, previous - 1e-15);
      previous = value;
    }
    // Inverse values round-trip.
    for (double y : {0.2, 0.5, 0.9}) {
      const double x = fP.calcInverseValue(y, r.thetaP1);
      EXPECT_NEAR(fP.calcValue(x), y, 1e-9);
    }
  }
}

/// Every curve of every dataset row (24 Gymnast, 36 Anderson 2007) and the
/// other factory curves, for the continuity and derivative checks.
std::vector<std::pair<std::string, SmoothSegmentedFunction> > allCurves() {
  using namespace RigidBodyDynamics::Addons::Muscle;
  std::vector<std::pair<std::string, SmoothSegmentedFunction> > curves;
  const auto addMuscle = [&](const Millard2016TorqueMuscle& m, const std::string& name) {
    curves.emplace_back(name + " fA", m.getActiveTorqueAngleCurve());
    curves.emplace_back(name + " fP", m.getPassiveTorqueAngleCurve());
    curves.emplace_back(name + " fV", m.getTorqueAngularVelocityCurve());
  };
  for (int entry = 0; entry < JointTorqueSet::Last; ++entry) {
    const SubjectInformation subject{GenderSet::Male, AgeGroupSet::Young18To25, 1.72, 81.7};
    addMuscle(Millard2016TorqueMuscle(DataSet::Gymnast, subject, entry, 0., 1., 1., "g"),
              std::string("Gymnast ") + JointTorqueSet::names[entry]);
  }
  for (int entry = 0; entry < Anderson2007::LastJointTorque; ++entry)
    for (int age = 0; age < AgeGroupSet::Last; ++age)
      for (int gender = 0; gender < GenderSet::Last; ++gender) {
        const SubjectInformation subject{static_cast<GenderSet::item>(gender),
                                         static_cast<AgeGroupSet::item>(age), 1.7, 70.};
        addMuscle(Millard2016TorqueMuscle(DataSet::Anderson2007, subject, entry, 0., 1., 1., "a"),
                  std::string("Anderson2007 ") + JointTorqueSet::names[entry] + " " +
                      GenderSet::names[gender] + " " + AgeGroupSet::names[age]);
      }
  const std::pair<const char*, Row> rows[] = {{"HipExtension", kHipExtension},
                                              {"HipFlexion", kHipFlexion},
                                              {"KneeExtension", kKneeExtension},
                                              {"LumbarFlexion", kLumbarFlexion},
                                              {"WristRadialDeviation", kWristRadialDeviation}};
  for (const auto& r : rows) {
    curves.emplace_back(std::string(r.first) + " fA", active(r.second));
    curves.emplace_back(std::string(r.first) + " fP", passive(r.second));
    curves.emplace_back(std::string(r.first) + " fV", velocity(r.second));
  }
  SmoothSegmentedFunction f;
  Factory::createAnderson2007ActiveTorqueAngleCurve(1.2, 0.8, "anderson tA", f);
  curves.emplace_back("anderson tA", f);
  Factory::createAnderson2007ActiveTorqueVelocityCurve(0.5, 2.0, 0.3, 1.1, 1.4, "anderson tV", f);
  curves.emplace_back("anderson tV", f);
  Factory::createAnderson2007PassiveTorqueAngleCurve(70. * 1.8 * 9.81, 0.2, -0.003, -5.0, 0.002,
                                                     4.0, "anderson tP", f);
  curves.emplace_back("anderson tP", f);
  Factory::createTendonTorqueAngleCurve(0.05, "tendon", f);
  curves.emplace_back("tendon", f);
  Factory::createDampingBlendingCurve(-0.5, "damping", f);
  curves.emplace_back("damping", f);
  return curves;
}

TEST(CurveContinuity, C2AtEveryKnotAndDerivativesMatchDifferences) {
  for (const auto& entry : allCurves()) {
    const SmoothSegmentedFunction& f = entry.second;
    MatrixNd X, Y;
    f.getXControlPoints(X);
    f.getYControlPoints(Y);
    // Left and right limits at each knot: the end of section s and the start of s + 1.
    for (Eigen::Index s = 0; s + 1 < X.rows(); ++s) {
      const VectorNd xl = X.row(s).transpose(), yl = Y.row(s).transpose();
      const VectorNd xr = X.row(s + 1).transpose(), yr = Y.row(s + 1).transpose();
      EXPECT_NEAR(yl[5], yr[0], 1e-12) << entry.first;
      for (int order = 1; order <= 2; ++order) {
        const double left =
            SegmentedQuinticBezierToolkit::calcQuinticBezierCurveDerivDYDX(1., xl, yl, order);
        const double right =
            SegmentedQuinticBezierToolkit::calcQuinticBezierCurveDerivDYDX(0., xr, yr, order);
        EXPECT_LE(std::fabs(left - right), 1e-9 * std::max(1., std::fabs(left)))
            << entry.first << " knot " << s << " order " << order << ": " << left << " vs "
            << right;
      }
    }
    // Orders 1-3 against central differences of the order below, away from knots.
    const VectorNd domain = f.getCurveDomain();
    for (int k = 1; k < 20; ++k) {
      const double x = domain[0] + (domain[1] - domain[0]) * (k + 0.37) / 20.5;
      bool near_knot = false;
      for (Eigen::Index s = 0; s < X.rows(); ++s)
        near_knot = near_knot || std::fabs(x - X(s, 5)) < 1e-3 * (domain[1] - domain[0]) ||
                    std::fabs(x - X(s, 0)) < 1e-3 * (domain[1] - domain[0]);
      if (near_knot) continue;
      for (int order = 1; order <= 3; ++order) {
        const double h = 1e-5 * (domain[1] - domain[0]);
        const double fd =
            (f.calcDerivative(x + h, order - 1) - f.calcDerivative(x - h, order - 1)) / (2 * h);
        const double exact = f.calcDerivative(x, order);
        EXPECT_NEAR(exact, fd,
                    1e-5 * std::max(1., std::fabs(exact)) +
                        1e-9 * std::fabs(f.calcDerivative(x, order + 1)) * (domain[1] - domain[0]))
            << entry.first << " order " << order << " at " << x;
      }
    }
  }
}

TEST(CurveIO, SampledCurveAndCsv) {
  const SmoothSegmentedFunction f = velocity(kHipExtension);
  const MatrixNd samples = f.calcSampledCurve(3, -1.5, 1.5);
  EXPECT_EQ(samples.cols(), 5);
  EXPECT_GT(samples.rows(), 400);
  const std::string dir = ::testing::TempDir();
  f.printCurveToCSVFile(dir, "sinew_tv_curve", -1.5, 1.5);
  std::ifstream csv(dir + "/sinew_tv_curve.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "x,y,dy/dx,d2y/dx2");
  EXPECT_THROW(f.printCurveToCSVFile("/nonexistent/dir", "x", -1, 1), Errors::RBDLInvalidFileError);
}

TEST(CurveErrors, InvalidParametersAreNamed) {
  SmoothSegmentedFunction f;
  const auto message = sinew_test::errorMessage;
  EXPECT_NE(message([&] { f.calcValue(0.3); }).find("not been set"), std::string::npos);
  EXPECT_NE(message([&] {
              Factory::createGaussianShapedActiveTorqueAngleCurve(1., 0., "g", f);
            }).find("'g'"),
            std::string::npos);
  EXPECT_NE(message([&] { Factory::createPassiveTorqueAngleCurve(1., 1., "p", f); }).find("'p'"),
            std::string::npos);
  EXPECT_NE(message([&] {
              Factory::createTorqueVelocityCurve(1.0, 0.2, "v", f);
            }).find("tvAtEccentricOmegaMax"),
            std::string::npos);
  EXPECT_NE(message([&] {
              Factory::createTorqueVelocityCurve(1.2, 0.6, "v", f);
            }).find("tvAtHalfConcentricOmegaMax"),
            std::string::npos);
  EXPECT_NE(message([&] {
              Factory::createGaussianShapedActiveTorqueAngleCurve(1., 1., 0., 0., 1.5, "c", f);
            }).find("curviness"),
            std::string::npos);
  EXPECT_NE(message([&] {
              SegmentedQuinticBezierToolkit::calcQuinticBezierCornerControlPoints(0, 0, -1, 1, 1,
                                                                                  -1, 0.5);
            }).find("do not form a corner"),
            std::string::npos);
  const SmoothSegmentedFunction g = velocity(kHipExtension);
  EXPECT_NE(message([&] { g.calcDerivative(0.2, 7); }).find("order must be 0 to 6"),
            std::string::npos);
  EXPECT_NE(message([&] { g.calcValue(std::nan("")); }).find("not finite"), std::string::npos);
  EXPECT_THROW(
      SmoothSegmentedFunction(MatrixNd::Zero(5, 2), MatrixNd::Zero(5, 2), 0, 1, 0, 1, 0, 0, "bad"),
      Errors::RBDLSizeMismatchError);
  VectorNd two(2);
  EXPECT_THROW(g.calcValue(two), Errors::RBDLDofMismatchError);
  // A domain with x0 > x1, or end values that are not the curve's ends, were
  // accepted (issue 28).
  const MatrixNd P =
      SegmentedQuinticBezierToolkit::calcQuinticBezierCornerControlPoints(0, 0, 0, 1, 1, 2, 0.5);
  const MatrixNd X = P.col(0), Y = P.col(1);
  EXPECT_NO_THROW(SmoothSegmentedFunction(X, Y, 0, 1, 0, 1, 0, 2, "ok"));
  EXPECT_NE(message([&] {
              SmoothSegmentedFunction(X, Y, 1, 0, 0, 1, 0, 2, "rev");
            }).find("'rev': expected x0 < x1, got x0 = 1, x1 = 0"),
            std::string::npos);
  EXPECT_NE(message([&] { SmoothSegmentedFunction(X, Y, 0, 1, 0.5, 1, 0, 2, "y0"); })
                .find("'y0': inconsistent control points: expected the first y control point "
                      "(y0) = 0.5, got 0"),
            std::string::npos);
  EXPECT_NE(message([&] {
              SmoothSegmentedFunction(X, Y, 0, 2, 0, 1, 0, 2, "x1");
            }).find("the last x control point (x1)"),
            std::string::npos);
  // RBDL's constant curve on the empty domain [0, 0] stays accepted; an
  // empty domain under a curve that is not constant does not.
  const MatrixNd Zero = MatrixNd::Zero(6, 1);
  EXPECT_NO_THROW(SmoothSegmentedFunction(X, Zero, 0, 0, 0, 0, 0, 0, "flat"));
  EXPECT_NE(message([&] {
              SmoothSegmentedFunction(X, Y, 0, 0, 0, 1, 0, 2, "empty");
            }).find("expected x0 < x1"),
            std::string::npos);
  MatrixNd X2(6, 2), Y2(6, 2);
  X2 << X, (X.array() + 1.).matrix();
  Y2 << Y, (Y.array() + 0.5).matrix();
  EXPECT_NE(message([&] {
              SmoothSegmentedFunction(X2, Y2, 0, 2, 0, 1.5, 0, 2, "gap");
            }).find("the start y of a section"),
            std::string::npos);
  EXPECT_NE(message([&] {
              SegmentedQuinticBezierToolkit::calcQuinticBezierCornerControlPoints(1, 0, 0, 0, 1, 2,
                                                                                  0.5);
            }).find("x0 < x1"),
            std::string::npos);
}

}  // namespace
