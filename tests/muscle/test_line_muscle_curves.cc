// RBDL's line-type muscle curves (MuscleFunctionFactory) and the add-on's
// CSV helpers (csvtools.h): each curve's defining values and slopes at its
// ends, its extrapolation, the inverse force-velocity curve, bad input.
#include <gtest/gtest.h>
#include <rbdl/addons/muscle/MuscleFunctionFactory.h>
#include <rbdl/addons/muscle/csvtools.h>
#include <rbdl/rbdl_errors.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using RigidBodyDynamics::Addons::Geometry::SmoothSegmentedFunction;
using RigidBodyDynamics::Addons::Muscle::MuscleFunctionFactory;
namespace Errors = RigidBodyDynamics::Errors;

namespace {

const double kTol = 1e-9;

/// Expects value and slope of `f` at x.
void expectPoint(const SmoothSegmentedFunction& f, double x, double value, double slope,
                 const char* what) {
  EXPECT_NEAR(f.calcValue(x), value, kTol) << what << " value at " << x;
  EXPECT_NEAR(f.calcDerivative(x, 1), slope, 1e-7) << what << " slope at " << x;
}

TEST(MuscleFunctionFactory, ActiveForceLength) {
  SmoothSegmentedFunction f;
  const double lce0 = 0.5, lce1 = 0.75, lce2 = 1., lce3 = 1.5, ymin = 0.1, slope = 0.75;
  MuscleFunctionFactory::createFiberActiveForceLengthCurve(lce0, lce1, lce2, lce3, ymin, slope, 0.9,
                                                           "fal", f);
  expectPoint(f, lce0, ymin, 0., "fal");
  expectPoint(f, lce1, 1. - 0.5 * slope * (lce2 - lce1), slope, "fal");
  expectPoint(f, lce2, 1., 0., "fal");
  expectPoint(f, lce3, ymin, 0., "fal");
  expectPoint(f, 0.2, ymin, 0., "fal below lce0");
  expectPoint(f, 2.0, ymin, 0., "fal beyond lce3");
  for (double x = lce0; x <= lce3; x += 0.01)
    EXPECT_LE(f.calcValue(x), 1. + kTol) << x;
}

TEST(MuscleFunctionFactory, ForceVelocityAndItsInverse) {
  const double fmaxE = 1.8, dC = 0.1, dNearC = 0.25, dIso = 5., dE = 0.1, dNearE = 0.15;
  SmoothSegmentedFunction fv, fvInv;
  MuscleFunctionFactory::createFiberForceVelocityCurve(fmaxE, dC, dNearC, dIso, dE, dNearE, 0.1,
                                                       0.75, "fv", fv);
  MuscleFunctionFactory::createFiberForceVelocityInverseCurve(fmaxE, dC, dNearC, dIso, dE, dNearE,
                                                              0.1, 0.75, "fvInv", fvInv);
  expectPoint(fv, -1., 0., dC, "fv");
  expectPoint(fv, 0., 1., dIso, "fv");
  expectPoint(fv, 1., fmaxE, dE, "fv");
  EXPECT_NEAR(fv.calcDerivative(-0.9, 1), dNearC, 1e-7);
  EXPECT_NEAR(fv.calcDerivative(0.9, 1), dNearE, 1e-7);
  expectPoint(fvInv, 0., -1., 1. / dC, "fvInv");
  expectPoint(fvInv, 1., 0., 1. / dIso, "fvInv");
  expectPoint(fvInv, fmaxE, 1., 1. / dE, "fvInv");
  for (double v = -1.2; v <= 1.2; v += 0.05)
    EXPECT_NEAR(fvInv.calcValue(fv.calcValue(v)), v, 1e-8) << v;
  // The inverse needs non-zero end slopes.
  EXPECT_THROW(MuscleFunctionFactory::createFiberForceVelocityInverseCurve(
                   fmaxE, 0., dNearC, dIso, dE, dNearE, 0.1, 0.75, "fvInv", fvInv),
               Errors::RBDLInvalidParameterError);
}

TEST(MuscleFunctionFactory, CompressiveCurves) {
  const double half_pi = 2. * std::atan(1.);
  SmoothSegmentedFunction phi, cosPhi, length;
  const double phi0 = half_pi * 8. / 9., kPhi = 8.389863790885878;
  MuscleFunctionFactory::createFiberCompressiveForcePennationCurve(phi0, kPhi, 0., "phi", phi);
  expectPoint(phi, phi0, 0., 0., "phi");
  expectPoint(phi, half_pi, 1., kPhi, "phi");
  expectPoint(phi, 0.5 * phi0, 0., 0., "phi below phi0");
  const double cosPhi0 = std::cos(phi0), kCos = -1.2 / cosPhi0;
  MuscleFunctionFactory::createFiberCompressiveForceCosPennationCurve(cosPhi0, kCos, 0.5, "cos",
                                                                      cosPhi);
  expectPoint(cosPhi, 0., 1., kCos, "cosPhi");
  expectPoint(cosPhi, cosPhi0, 0., 0., "cosPhi");
  expectPoint(cosPhi, 0.9, 0., 0., "cosPhi beyond cosPhi0");
  const double l0 = 0.6, kLength = -8.389863790885878;
  MuscleFunctionFactory::createFiberCompressiveForceLengthCurve(l0, kLength, 0.1, "fce", length);
  expectPoint(length, 0., 1., kLength, "fce");
  expectPoint(length, l0, 0., 0., "fce");
  expectPoint(length, 1., 0., 0., "fce beyond l0");
}

TEST(MuscleFunctionFactory, FiberAndTendonForceLength) {
  SmoothSegmentedFunction fpe, fse;
  const double eZero = 0., eIso = 0.6, kIso = 4. / (eIso - eZero), kLow = 0.025 * kIso;
  MuscleFunctionFactory::createFiberForceLengthCurve(eZero, eIso, kLow, kIso, 0.5, "fpe", fpe);
  expectPoint(fpe, 1. + eZero, 0., 0., "fpe");
  expectPoint(fpe, 1. + eIso, 1., kIso, "fpe");
  expectPoint(fpe, 0.8, 0., 0., "fpe below slack");
  expectPoint(fpe, 2., 1. + kIso * (1. - eIso), kIso, "fpe linear beyond eIso");
  const double e0 = 0.04, kT = 42.79679348815859, fToe = 1. / 3.;
  MuscleFunctionFactory::createTendonForceLengthCurve(e0, kT, fToe, 0.75, "fse", fse);
  expectPoint(fse, 1., 0., 0., "fse");
  expectPoint(fse, 1. + e0, 1., kT, "fse");
  const double xToe = 1. + e0 - (1. - fToe) / kT;
  expectPoint(fse, xToe, fToe, kT, "fse at the toe's end");
  expectPoint(fse, 0.9, 0., 0., "fse slack");
  for (double x = 1.; x < 1.06; x += 0.002)
    EXPECT_GE(fse.calcDerivative(x, 1), -kTol) << x;
}

TEST(MuscleFunctionFactory, BadParametersAreNamed) {
  SmoothSegmentedFunction f;
  try {
    MuscleFunctionFactory::createTendonForceLengthCurve(0.04, 10., 1. / 3., 0.75, "soleus", f);
    FAIL() << "no exception";
  } catch (const Errors::RBDLInvalidParameterError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("createTendonForceLengthCurve"), std::string::npos) << m;
    EXPECT_NE(m.find("'soleus'"), std::string::npos) << m;
    EXPECT_NE(m.find("kIso"), std::string::npos) << m;
    EXPECT_NE(m.find("got 10"), std::string::npos) << m;
  }
  EXPECT_THROW(MuscleFunctionFactory::createFiberActiveForceLengthCurve(0.5, 0.4, 1., 1.5, 0.1, 0.7,
                                                                        0.9, "fal", f),
               Errors::RBDLInvalidParameterError);
  EXPECT_THROW(MuscleFunctionFactory::createFiberForceLengthCurve(0., 0.6, 0.1, 6.7, 1.5, "c", f),
               Errors::RBDLInvalidParameterError);
  EXPECT_THROW(MuscleFunctionFactory::createFiberCompressiveForceLengthCurve(0.6, 8., 0.1, "c", f),
               Errors::RBDLInvalidParameterError);
  EXPECT_THROW(MuscleFunctionFactory::createFiberForceVelocityCurve(std::nan(""), 0.1, 0.25, 5.,
                                                                    0.1, 0.15, 0.1, 0.75, "fv", f),
               Errors::RBDLInvalidParameterError);
}

std::string tempPath(const char* name) {
  return ::testing::TempDir() + name + std::to_string(::getpid()) + ".csv";
}

TEST(CsvTools, RoundTripWithHeader) {
  const std::string path = tempPath("csvtools_round_trip");
  const std::vector<std::vector<double> > m{{1.5, -2., 3.25e-9}, {0.1, 0.2, 0.3}};
  printMatrixToFile(m, "a,b,c", path);
  const std::vector<std::vector<double> > back = readMatrixFromFile(path, 1);
  ASSERT_EQ(back.size(), 2u);
  for (size_t i = 0; i < m.size(); ++i) {
    ASSERT_EQ(back[i].size(), 3u);
    for (size_t j = 0; j < 3; ++j)
      EXPECT_DOUBLE_EQ(back[i][j], m[i][j]);
  }
  printMatrixToFile(std::vector<std::vector<int> >{{1, 2}, {3, 4}}, "", path);
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "1, 2");
  EXPECT_EQ(readMatrixFromFile(path, 0)[1][1], 4.);
  std::remove(path.c_str());
}

TEST(CsvTools, BadFilesAreNamed) {
  EXPECT_THROW(readMatrixFromFile("/nonexistent/file.csv", 0), Errors::RBDLInvalidFileError);
  const std::string path = tempPath("csvtools_bad");
  {
    std::ofstream out(path);
    out << "1, 2\n3, x\n";
  }
  try {
    readMatrixFromFile(path, 0);
    FAIL() << "no exception";
  } catch (const Errors::RBDLFileParseError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("line 2, column 2"), std::string::npos) << m;
    EXPECT_NE(m.find("'x'"), std::string::npos) << m;
  }
  {
    std::ofstream out(path);
    out << "1, 2\n3\n";
  }
  EXPECT_THROW(readMatrixFromFile(path, 0), Errors::RBDLFileParseError);
  std::remove(path.c_str());
}

}  // namespace
