// A user program built against Sinew the ways users build it (find_package on an install or a
// build tree, add_subdirectory, pkg-config; see run-consumer-tests): it loads a URDF model, runs
// the articulated-body algorithm, evaluates a Millard 2016 torque muscle, and checks both results
// against values derived independently of Sinew.
//
// Usage: sinew-consumer two_link_arm.urdf
#include <rbdl/addons/muscle/muscle.h>
#include <rbdl/addons/urdfreader/urdfreader.h>
#include <rbdl/rbdl.h>
#include <rbdl/rbdl_config.h>

#include <cmath>
#include <cstdio>
#include <exception>

// The installed rbdl_config.h must announce every add-on this program links.
#if !defined(RBDL_BUILD_ADDON_URDFREADER) || !defined(RBDL_BUILD_ADDON_GEOMETRY) || \
    !defined(RBDL_BUILD_ADDON_MUSCLE)
#error "rbdl_config.h does not announce the urdfreader, geometry and muscle add-ons"
#endif

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;
using namespace RigidBodyDynamics::Addons::Muscle;

namespace {

/// Parameters of two_link_arm.urdf: masses (kg), upper-arm length, distances of the centres of
/// mass from their joints (m), and moments of inertia about the joint axis at the centres of
/// mass (kg m^2).
struct TwoLinkArm {
  double m1 = 2.0, m2 = 1.5, l1 = 0.8, c1 = 0.35, c2 = 0.3, i1 = 0.12, i2 = 0.06;
  double g = 9.81;  ///< m/s^2, along -z
};

/// Joint accelerations (rad/s^2) of the arm from the textbook Lagrange equations
/// H(q) qdd + C(q, qd) + G(q) = tau. Both joints turn about +y, so a positive angle lowers the
/// link (z = -r sin q for a point at distance r along the link).
Vector2d closedFormAccelerations(const TwoLinkArm& a, const Vector2d& q, const Vector2d& qd,
                                 const Vector2d& tau) {
  const double cos2 = std::cos(q[1]), sin2 = std::sin(q[1]);
  Matrix2d h;
  h(0, 0) = a.i1 + a.i2 + a.m1 * a.c1 * a.c1 +
            a.m2 * (a.l1 * a.l1 + a.c2 * a.c2 + 2. * a.l1 * a.c2 * cos2);
  h(0, 1) = h(1, 0) = a.i2 + a.m2 * (a.c2 * a.c2 + a.l1 * a.c2 * cos2);
  h(1, 1) = a.i2 + a.m2 * a.c2 * a.c2;
  const double k = -a.m2 * a.l1 * a.c2 * sin2;
  const Vector2d coriolis(k * (2. * qd[0] * qd[1] + qd[1] * qd[1]), -k * qd[0] * qd[0]);
  const Vector2d gravity(
      -a.g * ((a.m1 * a.c1 + a.m2 * a.l1) * std::cos(q[0]) + a.m2 * a.c2 * std::cos(q[0] + q[1])),
      -a.g * a.m2 * a.c2 * std::cos(q[0] + q[1]));
  return h.ldlt().solve(tau - coriolis - gravity);
}

}  // namespace

int main(int argc, char* argv[]) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s two_link_arm.urdf\n", argv[0]);
    return 2;
  }
  try {
    std::printf("Sinew %s (RBDL API %d.%d.%d), add-ons: urdfreader geometry muscle%s\n",
                SINEW_VERSION_STRING, RBDL_API_VERSION >> 16, (RBDL_API_VERSION >> 8) & 0xff,
                RBDL_API_VERSION & 0xff,
#ifdef RBDL_BUILD_ADDON_MUSCLE_FITTING
                " (with fitting)"
#else
                ""
#endif
    );

    Model model;
    Addons::URDFReadFromFile(argv[1], &model, false);
    std::printf("model %s: q_size %u, qdot_size %u\n", argv[1], model.q_size, model.qdot_size);
    if (model.q_size != 2 || model.qdot_size != 2) {
      std::fprintf(stderr, "expected the two-link arm (q_size 2)\n");
      return 1;
    }

    const Vector2d q(0.3, -0.7), qd(0.5, 1.1), tau(0.2, -0.1);
    VectorNd qdd = VectorNd::Zero(2);
    ForwardDynamics(model, VectorNd(q), VectorNd(qd), VectorNd(tau), qdd);
    const Vector2d expected = closedFormAccelerations(TwoLinkArm(), q, qd, tau);
    const double aba_error = (Vector2d(qdd) - expected).cwiseAbs().maxCoeff();
    std::printf(
        "ABA qdd = (%.10f, %.10f) rad/s^2, closed form (%.10f, %.10f), max |difference| %.3g\n",
        qdd[0], qdd[1], expected[0], expected[1], aba_error);

    // RBDL 3.3.1's value for this call is 132.0685 N m (Gymnast hip extensors, young man).
    SubjectInformation subject{GenderSet::Male, AgeGroupSet::Young18To25, 1.732, 69.0};
    Millard2016TorqueMuscle hip(DataSet::Gymnast, subject, Gymnast::HipExtension, 0., 1., 1.,
                                "hip extension");
    const double hip_torque = hip.calcJointTorque(M_PI / 3., 0.1, 0.77);
    std::printf("Gymnast hip extension at q = pi/3 rad, qdot = 0.1 rad/s, a = 0.77: %.4f N m\n",
                hip_torque);

    const bool ok = aba_error < 1e-10 && std::fabs(hip_torque - 132.0685) < 1e-3;
    std::printf("consumer: %s\n", ok ? "ok" : "MISMATCH");
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
