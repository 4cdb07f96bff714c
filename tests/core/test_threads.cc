// One const Model shared by several threads, each with its own Data, gives
// the same results as a serial run.
#include <thread>

#include "test_helpers.h"

using namespace sinew_test;

namespace {

struct Results {
  std::vector<VectorNd> qdd, tau;
  std::vector<MatrixNd> H, G;
};

Results evaluate(const Model& model, Data& data, const std::vector<VectorNd>& qs,
                 const std::vector<VectorNd>& vs) {
  Results r;
  const unsigned int n = model.qdot_size;
  const unsigned int body = static_cast<unsigned int>(model.mBodies.size()) - 1;
  for (size_t k = 0; k < qs.size(); ++k) {
    VectorNd qdd(n), tau(n);
    MatrixNd H = MatrixNd::Zero(n, n), G = MatrixNd::Zero(3, n);
    ForwardDynamics(model, data, qs[k], vs[k], vs[k], qdd);
    InverseDynamics(model, data, qs[k], vs[k], qdd, tau);
    CompositeRigidBodyAlgorithm(model, data, qs[k], H);
    CalcPointJacobian(model, data, qs[k], body, Vector3d(0.1, 0.2, 0.3), G);
    r.qdd.push_back(qdd);
    r.tau.push_back(tau);
    r.H.push_back(H);
    r.G.push_back(G);
  }
  return r;
}

TEST(Threads, SharedModelWithDataPerThreadMatchesSerialRun) {
  TreeOptions options;
  options.floating_base = true;
  options.bodies = 12;
  const Model model = randomTree(17, options);
  std::mt19937 rng(1);
  std::vector<VectorNd> qs, vs;
  for (int k = 0; k < 200; ++k) {
    qs.push_back(randomQ(model, rng));
    vs.push_back(randomVector(model.qdot_size, rng));
  }
  Data serial_data(model);
  const Results serial = evaluate(model, serial_data, qs, vs);
  const int thread_count = 4;
  std::vector<Results> results(thread_count);
  std::vector<std::thread> threads;
  for (int t = 0; t < thread_count; ++t)
    threads.emplace_back([&, t] {
      Data data(model);
      results[t] = evaluate(model, data, qs, vs);
    });
  for (std::thread& thread : threads)
    thread.join();
  for (int t = 0; t < thread_count; ++t)
    for (size_t k = 0; k < qs.size(); ++k) {
      EXPECT_LE((results[t].qdd[k] - serial.qdd[k]).norm(), 1e-14 * serial.qdd[k].norm());
      EXPECT_LE((results[t].tau[k] - serial.tau[k]).norm(), 1e-14 * serial.tau[k].norm());
      EXPECT_LE((results[t].H[k] - serial.H[k]).norm(), 1e-14 * serial.H[k].norm());
      EXPECT_LE((results[t].G[k] - serial.G[k]).norm(), 1e-14 * serial.G[k].norm());
    }
}

TEST(Threads, CopyingOneSharedConstraintSetIsARead) {
  // ConstraintSet::Copy() wrote to its source, a data race when threads copy
  // one shared set (ThreadSanitizer reports it in the sanitizer stage).
  TreeOptions options;
  options.floating_base = true;
  options.bodies = 5;
  const Model model = randomTree(11, options);
  const unsigned int body = static_cast<unsigned int>(model.mBodies.size()) - 1;
  ConstraintSet shared;
  shared.AddContactConstraint(body, Vector3d(0.1, 0., 0.), Vector3d(0., 0., 1.));
  shared.AddContactConstraint(body, Vector3d(0.1, 0., 0.), Vector3d(1., 0., 0.));
  shared.Bind(model);
  const ConstraintSet& source = shared;
  std::mt19937 rng(5);
  const VectorNd q = randomQ(model, rng), v = randomVector(model.qdot_size, rng);
  auto solve = [&](VectorNd& qdd) {
    ConstraintSet mine = source.Copy();
    mine.Bind(model);
    Data data(model);
    qdd.resize(model.qdot_size);
    ForwardDynamicsConstraintsDirect(model, data, q, v, v, mine, qdd);
  };
  VectorNd serial;
  solve(serial);
  std::vector<VectorNd> results(4);
  std::vector<std::thread> threads;
  for (VectorNd& result : results)
    threads.emplace_back([&solve, &result] { solve(result); });
  for (std::thread& t : threads)
    t.join();
  for (const VectorNd& result : results)
    EXPECT_EQ(result, serial);
}

}  // namespace
