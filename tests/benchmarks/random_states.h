// The 1000 seeded random states every core benchmark and the callgrind driver
// run over: q uniform in [-1, 1] with unit quaternions for spherical joints,
// qdot and tau uniform in [-1, 1].
#ifndef SINEW_BENCHMARKS_RANDOM_STATES_H
#define SINEW_BENCHMARKS_RANDOM_STATES_H

#include <rbdl/rbdl.h>

#include <random>
#include <vector>

namespace sinew_bench {

struct RandomStates {
  std::vector<RigidBodyDynamics::Math::VectorNd> q, qd, tau;
};

inline RandomStates randomStates(const RigidBodyDynamics::Model& model, int count = 1000) {
  using namespace RigidBodyDynamics;
  using namespace RigidBodyDynamics::Math;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1., 1.);
  const unsigned int n = model.qdot_size;
  RandomStates states;
  for (int k = 0; k < count; ++k) {
    VectorNd a(model.q_size), b(n), c(n);
    for (unsigned int i = 0; i < model.q_size; ++i)
      a[i] = u(rng);
    for (unsigned int i = 0; i < n; ++i)
      b[i] = u(rng), c[i] = u(rng);
    for (unsigned int i = 1; i < model.mJoints.size(); ++i)
      if (model.mJoints[i].mJointType == JointTypeSpherical) {
        const Vector4d quat(u(rng), u(rng), u(rng), u(rng));
        model.SetQuaternion(i, Quaternion(Vector4d(quat.normalized())), a);
      }
    states.q.push_back(a);
    states.qd.push_back(b);
    states.tau.push_back(c);
  }
  return states;
}

}  // namespace sinew_bench

#endif
