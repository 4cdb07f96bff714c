// Spatial algebra, quaternions and math utilities against their 6x6 matrix
// definitions (Featherstone chapter 2).
#include <rbdl/tpl/SinCos.h>

#include <algorithm>
#include <limits>

#include "test_helpers.h"

using namespace sinew_test;

namespace {

TEST(SpatialTransform, OperationsMatchMatrixForms) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const SpatialTransform X = randomTransform(rng), Y = randomTransform(rng);
    const SpatialVector v(randomVector(6, rng)), f(randomVector(6, rng));
    EXPECT_TRUE(Near(SpatialVector(X.toMatrix() * v), X.apply(v), 1e-14));
    EXPECT_TRUE(Near(SpatialVector(X.toMatrix().transpose() * f), X.applyTranspose(f), 1e-14));
    EXPECT_TRUE(Near(SpatialVector(X.toMatrixAdjoint() * f), X.applyAdjoint(f), 1e-14));
    EXPECT_LT((X.toMatrixTranspose() - X.toMatrix().transpose()).norm(), 1e-14);
    // X^* = X^-T (Featherstone eq. 2.25).
    EXPECT_LT((X.toMatrixAdjoint() - X.toMatrix().inverse().transpose()).norm(), 1e-12);
    EXPECT_LT(((X * Y).toMatrix() - X.toMatrix() * Y.toMatrix()).norm(), 1e-13);
    EXPECT_LT((X.inverse().toMatrix() - X.toMatrix().inverse()).norm(), 1e-12);
    SpatialTransform Z = X;
    Z *= Y;
    EXPECT_LT((Z.toMatrix() - (X * Y).toMatrix()).norm(), 1e-14);
  }
}

TEST(SpatialRigidBodyInertia, OperationsMatchMatrixForms) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    const Body body = randomBody(rng);
    const SpatialRigidBodyInertia I = SpatialRigidBodyInertia::createFromMassComInertiaC(
        body.mMass, body.mCenterOfMass, body.mInertia);
    const SpatialVector v(randomVector(6, rng));
    EXPECT_TRUE(Near(SpatialVector(I.toMatrix() * v), SpatialVector(I * v), 1e-14));
    SpatialRigidBodyInertia J;
    J.createFromMatrix(I.toMatrix());
    EXPECT_LT((J.toMatrix() - I.toMatrix()).norm(), 1e-14);
    const SpatialTransform X = randomTransform(rng);
    // X^* I X^-1 and X^T I X (Featherstone eq. 2.66).
    EXPECT_LT((X.apply(I).toMatrix() - X.toMatrixAdjoint() * I.toMatrix() * X.inverse().toMatrix())
                  .norm(),
              1e-12);
    EXPECT_LT(
        (X.applyTranspose(I).toMatrix() - X.toMatrix().transpose() * I.toMatrix() * X.toMatrix())
            .norm(),
        1e-12);
    EXPECT_LT(((I + J).toMatrix() - 2.0 * I.toMatrix()).norm(), 1e-13);
    SpatialRigidBodyInertia K = X.applyTranspose(I);
    K += I;
    EXPECT_LT((K.toMatrix() - X.applyTranspose(I).toMatrix() - I.toMatrix()).norm(), 1e-13);
    // Articulated-inertia transform without 6x6 products.
    SpatialMatrix IA = SpatialMatrix::Zero();
    const SpatialMatrix A = I.toMatrix() + crossm(v) * crossm(v).transpose();
    TransformArticulatedInertiaToParent(X, A, IA);
    EXPECT_LT((IA - X.toMatrix().transpose() * A * X.toMatrix()).norm(), 1e-12);
  }
}

TEST(SpatialAlgebra, CrossProductsAndRotations) {
  std::mt19937 rng(3);
  const SpatialVector v(randomVector(6, rng)), w(randomVector(6, rng));
  EXPECT_TRUE(Near(SpatialVector(crossm(v) * w), crossm(v, w), 1e-14));
  EXPECT_TRUE(Near(SpatialVector(crossf(v) * w), crossf(v, w), 1e-14));
  EXPECT_LT((crossf(v) + crossm(v).transpose()).norm(), 1e-15);
  EXPECT_LT((Xrot(0.4, Vector3d(1., 0., 0.)).E - Xrotx(0.4).E).norm(), 1e-15);
  EXPECT_LT((Xrot(0.4, Vector3d(0., 1., 0.)).E - Xroty(0.4).E).norm(), 1e-15);
  EXPECT_LT((Xrot(0.4, Vector3d(0., 0., 1.)).E - Xrotz(0.4).E).norm(), 1e-15);
  EXPECT_LT((Xrotz(0.3).E - rotz(0.3)).norm(), 1e-15);
  // rotz(a) maps base vectors into a frame turned by +a: the x axis of that frame.
  EXPECT_TRUE(Near(Vector3d(std::cos(0.3), -std::sin(0.3), 0.),
                   Vector3d(rotz(0.3) * Vector3d(1, 0, 0)), 1e-15));
  const double h = 1e-7;
  EXPECT_LT((rotxdot(0.5, 2.0) - (rotx(0.5 + 2.0 * h) - rotx(0.5 - 2.0 * h)) / (2 * h)).norm(),
            1e-7);
  EXPECT_LT((rotydot(0.5, 2.0) - (roty(0.5 + 2.0 * h) - roty(0.5 - 2.0 * h)) / (2 * h)).norm(),
            1e-7);
  EXPECT_LT((rotzdot(0.5, 2.0) - (rotz(0.5 + 2.0 * h) - rotz(0.5 - 2.0 * h)) / (2 * h)).norm(),
            1e-7);
  EXPECT_LT((Xtrans_mat(Vector3d(1, 2, 3)) - Xtrans(Vector3d(1, 2, 3)).toMatrix()).norm(), 1e-15);
  EXPECT_LT((Xrotx_mat(0.2) - Xrotx(0.2).toMatrix()).norm(), 1e-15);
  EXPECT_LT((XtransRotZYXEuler(Vector3d(1, 2, 3), Vector3d(0.1, 0.2, 0.3)) -
             (Xrotz(0.1) * Xroty(0.2) * Xrotx(0.3) * Xtrans(Vector3d(1, 2, 3))).toMatrix())
                .norm(),
            1e-13);
}

TEST(MathTypes, ElementwiseConstructorsAndSet) {
  SpatialVector v(1., 2., 3., 4., 5., 6.);
  EXPECT_DOUBLE_EQ(v[5], 6.);
  v.set(6., 5., 4., 3., 2., 1.);
  EXPECT_DOUBLE_EQ(v[0], 6.);
  Vector3d a(1., 2., 3.);
  a.set(3., 2., 1.);
  EXPECT_DOUBLE_EQ(a[0], 3.);
  Matrix3d m(1., 2., 3., 4., 5., 6., 7., 8., 9.);
  EXPECT_DOUBLE_EQ(m(1, 0), 4.);
  const Vector3d sum = a + Vector3d(1., 1., 1.);
  EXPECT_DOUBLE_EQ(sum[2], 2.);
  MatrixNd ptr_matrix = MatrixFromPtr(2, 2, std::vector<double>{1, 2, 3, 4}.data());
  EXPECT_DOUBLE_EQ(ptr_matrix(0, 1), 2.);
  double values[3] = {1., 2., 3.};
  EXPECT_DOUBLE_EQ(VectorFromPtr(3, values)[2], 3.);
  SpatialMatrix S = SpatialMatrix::Zero();
  SpatialMatrixSetSubmatrix(S, 1, 0, Matrix3d::Identity());
  EXPECT_DOUBLE_EQ(S(3, 0), 1.);
  EXPECT_TRUE(SpatialMatrixCompareEpsilon(S, S, 1e-12));
  EXPECT_TRUE(SpatialVectorCompareEpsilon(v, v, 1e-12));
  EXPECT_LT((parallel_axis(Matrix3d::Zero(), 2., Vector3d(1., 0., 0.)) -
             Matrix3d(0., 0., 0., 0., 2., 0., 0., 0., 2.))
                .norm(),
            1e-15);
}

TEST(MathUtils, GaussianEliminationSolves) {
  std::mt19937 rng(4);
  MatrixNd A(4, 4);
  for (int k = 0; k < 16; ++k)
    A(k / 4, k % 4) = uniform(rng, -1, 1);
  const VectorNd b = randomVector(4, rng);
  VectorNd x;
  EXPECT_TRUE(LinSolveGaussElimPivot(A, b, x));
  EXPECT_TRUE(Near(b, VectorNd(A * x), 1e-12));
  EXPECT_FALSE(LinSolveGaussElimPivot(MatrixNd::Zero(3, 3), VectorNd::Ones(3), x));
}

TEST(MathUtils, EulerAngleRates) {
  std::mt19937 rng(5);
  const Vector3d zyx = randomVector3(rng, 1.0), rates = randomVector3(rng, 1.0),
                 rates_dot = randomVector3(rng, 1.0);
  // Body angular velocity from E(t) = rotx(x) roty(y) rotz(z): wx = -dE/dt E^T.
  const double h = 1e-6;
  auto E = [&](double t) {
    const Vector3d a = zyx + t * rates + 0.5 * t * t * rates_dot;
    return Matrix3d(rotx(a[2]) * roty(a[1]) * rotz(a[0]));
  };
  const Matrix3d W = -(E(h) - E(-h)) / (2 * h) * E(0).transpose();
  EXPECT_TRUE(Near(Vector3d(W(2, 1), W(0, 2), W(1, 0)),
                   angular_velocity_from_angle_rates(zyx, rates), 1e-8));
  const Vector3d global = E(0).transpose() * angular_velocity_from_angle_rates(zyx, rates);
  EXPECT_TRUE(Near(global, global_angular_velocity_from_rates(zyx, rates), 1e-12));
  auto omega = [&](double t) {
    return angular_velocity_from_angle_rates(zyx + t * rates, rates + t * rates_dot);
  };
  EXPECT_TRUE(Near(Vector3d((omega(h) - omega(-h)) / (2 * h)),
                   angular_acceleration_from_angle_rates(zyx, rates, rates_dot), 1e-7));
}

TEST(Quaternion, ConventionsMatchJointsAndMatrices) {
  std::mt19937 rng(6);
  for (int trial = 0; trial < 20; ++trial) {
    const Quaternion q = randomQuaternion(rng);
    const Matrix3d E = q.toMatrix();
    EXPECT_LT((E * E.transpose() - Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_TRUE(Near(q, Quaternion::fromMatrix(E) * (q[3] < 0 ? -1. : 1.), 1e-12));
    const Vector3d v = randomVector3(rng, 1.0);
    EXPECT_TRUE(Near(Vector3d(E * v), q.rotate(v), 1e-14));
    const Quaternion p = randomQuaternion(rng);
    // Composition: (p * q).toMatrix() = q.toMatrix() * p.toMatrix() for coordinate transforms.
    EXPECT_LT(((p * q).toMatrix() - q.toMatrix() * p.toMatrix()).norm(), 1e-14);
    const Vector3d angles = randomVector3(rng, 1.0);
    EXPECT_LT((Quaternion::fromZYXAngles(angles).toMatrix() -
               rotx(angles[2]) * roty(angles[1]) * rotz(angles[0]))
                  .norm(),
              1e-14);
    // RBDL's fromXYZAngles(v) = Az(v2) * Ay(v1) * Ax(v0).
    EXPECT_LT((Quaternion::fromXYZAngles(angles).toMatrix() -
               rotx(angles[0]) * roty(angles[1]) * rotz(angles[2]))
                  .norm(),
              1e-14);
    EXPECT_LT((Quaternion::fromYXZAngles(angles).toMatrix() -
               rotz(angles[2]) * rotx(angles[1]) * roty(angles[0]))
                  .norm(),
              1e-14);
    // omegaToQDot: body-frame angular velocity, checked against timeStep in the parent frame.
    const Vector3d omega = randomVector3(rng, 1.0);
    const double h = 1e-6;
    Quaternion qq = q;
    const Vector3d omega_parent = E.transpose() * omega;
    const Quaternion forward = qq.timeStep(omega_parent, h);
    const Quaternion backward = qq.timeStep(omega_parent, -h);
    EXPECT_TRUE(Near(q.omegaToQDot(omega), Vector4d((forward - backward) / (2 * h)), 1e-8));
    // slerp ends and midpoint norm.
    EXPECT_TRUE(Near(q, q.slerp(0., p), 1e-12));
    const Quaternion end = q.slerp(1., p);
    EXPECT_TRUE(Near(end * (end.dot(p) < 0 ? -1. : 1.), p, 1e-12));
    EXPECT_NEAR(q.slerp(0.3, p).norm(), 1.0, 1e-12);
  }
  EXPECT_TRUE(Near(Quaternion::fromGLRotate(90., 0., 0., 1.),
                   Quaternion::fromAxisAngle(Vector3d(0., 0., 1.), M_PI / 2), 1e-15));
  EXPECT_TRUE(Near(Quaternion(0, 0, 0, 1).conjugate(), Quaternion(0, 0, 0, 1), 0.));
}

using SinCosFunction = void (*)(double, double&, double&);

void sinCosBaseline(double x, double& s, double& c) {
  Internal::sinCos(x, s, c);
}

#if defined(__x86_64__) && !defined(__AVX2__) && (defined(__GNUC__) || defined(__clang__))
// As the library's AVX2 + FMA path compiles it: the polynomials contract to FMAs.
__attribute__((target("avx2,fma"), flatten)) void sinCosAvx2Fma(double x, double& s, double& c) {
  Internal::sinCos(x, s, c);
}
#endif

std::vector<SinCosFunction> sinCosVariants() {
  std::vector<SinCosFunction> variants{sinCosBaseline};
#if defined(__x86_64__) && !defined(__AVX2__) && (defined(__GNUC__) || defined(__clang__))
  if (IsInstructionSetAvailable(InstructionSet::Avx2Fma)) variants.push_back(sinCosAvx2Fma);
#endif
  return variants;
}

// The joint angles' sine and cosine (rbdl/tpl/SinCos.h) against the C
// library's: 2 eps relative, with an absolute floor of 2 eps 1e-6 near the
// zeros; compiled for the baseline and, where the CPU has it, AVX2 + FMA.
TEST(SinCos, AgreesWithTheCLibraryToTwoUnitsInTheLastPlace) {
  for (SinCosFunction sinCos : sinCosVariants()) {
    auto expectClose = [sinCos](double x) {
      double s = 0.0, c = 0.0;
      sinCos(x, s, c);
      const double eps = std::numeric_limits<double>::epsilon();
      EXPECT_LE(std::abs(s - std::sin(x)), 2 * eps * std::max(std::abs(std::sin(x)), 1e-6))
          << "sin at x = " << x;
      EXPECT_LE(std::abs(c - std::cos(x)), 2 * eps * std::max(std::abs(std::cos(x)), 1e-6))
          << "cos at x = " << x;
    };
    std::mt19937 rng(3);
    for (double range : {1.0, 10.0, 1e3, 1e5})
      for (int i = 0; i < 20000; ++i)
        expectClose(uniform(rng, -range, range));
    // The quadrant boundaries, where the reduction cancels most.
    for (int k = -70000; k <= 70000; k += 7)
      for (double offset : {0.0, 1e-13, -1e-9, 0.3})
        expectClose(k * (M_PI / 2) + offset);
    for (double x : {0.0, -0.0, 1e-310, 1e-20, M_PI / 4, 1e5, -1e5})
      expectClose(x);
    // Beyond |x| = 1e5 and for NaN the C library's own values.
    for (double x : {1e5 + 1, -3e7, 1e300}) {
      double s = 0.0, c = 0.0;
      sinCos(x, s, c);
      EXPECT_EQ(s, std::sin(x));
      EXPECT_EQ(c, std::cos(x));
    }
    double s = 0.0, c = 0.0;
    sinCos(std::numeric_limits<double>::quiet_NaN(), s, c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  }
}

}  // namespace
