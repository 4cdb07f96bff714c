// RBDL 3.3 source compatibility: names at the scope RBDL declares them and
// the behaviours RBDL programs rely on (see docs/coming-from-rbdl.md).
#include <gtest/gtest.h>
#include <rbdl/rbdl.h>

#include <sstream>

namespace {

// RBDL declares the logging names at global scope; a program without any
// using-directive calls them unqualified.
TEST(RbdlCompatLogging, GlobalNamesAsInRbdl) {
  ClearLogOutput();
  LogOutput << "kept";
  {
    LoggingGuard guard;
    LogOutput << " dropped";
  }
  EXPECT_EQ(LogOutput.str(), "kept");
  LogOutput << " appended";
  EXPECT_EQ(LogOutput.str(), "kept appended");
  ClearLogOutput();
  EXPECT_TRUE(LogOutput.str().empty());
}

TEST(RbdlCompatLogging, QualifiedNamesStillWork) {
  RigidBodyDynamics::ClearLogOutput();
  RigidBodyDynamics::LogOutput << "x";
  EXPECT_EQ(&RigidBodyDynamics::LogOutput, &::LogOutput);
  std::ostringstream target;
  {
    RigidBodyDynamics::LoggingGuard guard(target);
    ::LogOutput << "redirected";
  }
  EXPECT_EQ(target.str(), "redirected");
  EXPECT_EQ(::LogOutput.str(), "x");
  ClearLogOutput();
}

using namespace RigidBodyDynamics::Math;

// RBDL has set(...) on every fixed-size math type; each must assign row by row.
TEST(RbdlCompatMath, SetOnEveryFixedSizeType) {
  Vector3d v3;
  v3.set(1., 2., 3.);
  EXPECT_EQ(v3, Vector3d(1., 2., 3.));
  Vector4d v4;
  v4.set(1., 2., 3., 4.);
  EXPECT_EQ(v4(3), 4.);
  SpatialVector sv;
  sv.set(1., 2., 3., 4., 5., 6.);
  EXPECT_EQ(sv(5), 6.);
  Matrix3d m3;
  m3.set(0., 1., 2., 3., 4., 5., 6., 7., 8.);
  EXPECT_EQ(m3(1, 2), 5.);
  Matrix4d m4;
  m4.set(0., 1., 2., 3., 4., 5., 6., 7., 8., 9., 10., 11., 12., 13., 14., 15.);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      EXPECT_EQ(m4(r, c), 4. * r + c);
  EXPECT_EQ(m4, Matrix4d(0., 1., 2., 3., 4., 5., 6., 7., 8., 9., 10., 11., 12., 13., 14., 15.));
  SpatialMatrix sm;
  sm.set(0., 1., 2., 3., 4., 5., 6., 7., 8., 9., 10., 11., 12., 13., 14., 15., 16., 17., 18., 19.,
         20., 21., 22., 23., 24., 25., 26., 27., 28., 29., 30., 31., 32., 33., 34., 35.);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c)
      EXPECT_EQ(sm(r, c), 6. * r + c);
  SpatialMatrix_t sm_t;
  sm_t.set(0., 1., 2., 3., 4., 5., 6., 7., 8., 9., 10., 11., 12., 13., 14., 15., 16., 17., 18., 19.,
           20., 21., 22., 23., 24., 25., 26., 27., 28., 29., 30., 31., 32., 33., 34., 35.);
  EXPECT_EQ(sm_t, sm);
}

}  // namespace
