// The instruction-set paths of the double algorithms (rbdl/InstructionSet.h):
// selection, errors, and agreement of the paths on the seeded random trees.
#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "rbdl/InstructionSet.h"
#include "test_helpers.h"

using namespace sinew_test;

namespace {

/// Restores the path selected when the test started.
class InstructionSetGuard {
 public:
  InstructionSetGuard() : saved_(GetInstructionSet()) {}
  ~InstructionSetGuard() { SetInstructionSet(saved_); }

 private:
  InstructionSet saved_;
};

/// The outputs of every dispatched double algorithm at one state; the
/// derivatives only for models with constant motion subspaces.
std::vector<MatrixNd> evaluateAll(const Model& model, const VectorNd& q, const VectorNd& qd,
                                  const VectorNd& qdd, const VectorNd& tau,
                                  const std::vector<SpatialVector>& f_ext, bool derivatives) {
  Data data(model);
  const Eigen::Index n = model.qdot_size;
  std::vector<MatrixNd> out;
  VectorNd v = VectorNd::Zero(n);
  InverseDynamics(model, data, q, qd, qdd, v, &f_ext);
  out.push_back(v);
  NonlinearEffects(model, data, q, qd, v, &f_ext);
  out.push_back(v);
  ForwardDynamics(model, data, q, qd, tau, v, &f_ext);
  out.push_back(v);
  CalcMInvTimesTau(model, data, q, tau, v, true);
  out.push_back(v);
  MatrixNd H = MatrixNd::Zero(n, n);
  CompositeRigidBodyAlgorithm(model, data, q, H, true);
  out.push_back(H);
  if (!derivatives) return out;
  MatrixNd dq, dqd, dtau;
  InverseDynamicsDerivatives(model, data, q, qd, qdd, dq, dqd, &f_ext);
  out.push_back(dq);
  out.push_back(dqd);
  ForwardDynamicsDerivatives(model, data, q, qd, tau, v, dq, dqd, dtau, &f_ext);
  out.push_back(v);
  out.push_back(dq);
  out.push_back(dqd);
  out.push_back(dtau);
  return out;
}

TEST(InstructionSet, NamesAvailabilityAndSelection) {
  InstructionSetGuard guard;
  EXPECT_STREQ(GetInstructionSetName(InstructionSet::Baseline), "baseline");
  EXPECT_STREQ(GetInstructionSetName(InstructionSet::Avx2Fma), "avx2-fma");
  EXPECT_TRUE(IsInstructionSetAvailable(InstructionSet::Baseline));
  SetInstructionSet(InstructionSet::Baseline);
  EXPECT_EQ(GetInstructionSet(), InstructionSet::Baseline);
  if (IsInstructionSetAvailable(InstructionSet::Avx2Fma)) {
    SetInstructionSet(InstructionSet::Avx2Fma);
    EXPECT_EQ(GetInstructionSet(), InstructionSet::Avx2Fma);
  } else {
    EXPECT_ERROR(SetInstructionSet(InstructionSet::Avx2Fma), Errors::RBDLInvalidParameterError,
                 "SetInstructionSet: the avx2-fma path is not available");
    EXPECT_EQ(GetInstructionSet(), InstructionSet::Baseline);
  }
}

// ctest runs this with SINEW_INSTRUCTION_SET set (tests/CMakeLists.txt) and
// the path it expects in SINEW_TEST_EXPECTED_INSTRUCTION_SET.
TEST(InstructionSet, EnvironmentSelectsThePathAtLoad) {
  const char* expected = std::getenv("SINEW_TEST_EXPECTED_INSTRUCTION_SET");
  if (expected == nullptr) GTEST_SKIP() << "run by ctest with SINEW_INSTRUCTION_SET set";
  const std::string name = expected;
  const std::string best =
      IsInstructionSetAvailable(InstructionSet::Avx2Fma) ? "avx2-fma" : "baseline";
  EXPECT_EQ(GetInstructionSetName(GetInstructionSet()), name == "best" ? best : name);
}

TEST(InstructionSet, PathsAgreeOnEveryDispatchedAlgorithm) {
  if (!IsInstructionSetAvailable(InstructionSet::Avx2Fma))
    GTEST_SKIP() << "this library or CPU has only the baseline path";
  InstructionSetGuard guard;
  double worst = 0.0;
  auto compare = [&](const std::pair<std::string, Model>& named, bool derivatives) {
    const Model& model = named.second;
    std::mt19937 rng(7);
    const VectorNd q = randomQ(model, rng);
    const VectorNd qd = randomVector(model.qdot_size, rng);
    const VectorNd qdd = randomVector(model.qdot_size, rng);
    const VectorNd tau = randomVector(model.qdot_size, rng, 10.0);
    std::vector<SpatialVector> f_ext(model.mBodies.size());
    for (auto& f : f_ext)
      f = SpatialVector(randomVector(6, rng));
    SetInstructionSet(InstructionSet::Baseline);
    const std::vector<MatrixNd> baseline = evaluateAll(model, q, qd, qdd, tau, f_ext, derivatives);
    SetInstructionSet(InstructionSet::Avx2Fma);
    const std::vector<MatrixNd> avx2_fma = evaluateAll(model, q, qd, qdd, tau, f_ext, derivatives);
    ASSERT_EQ(baseline.size(), avx2_fma.size());
    for (size_t k = 0; k < baseline.size(); ++k) {
      const double difference = relativeError(avx2_fma[k], baseline[k]);
      worst = std::max(worst, difference);
      EXPECT_LT(difference, 1e-12) << named.first << ", output " << k;
    }
  };
  for (const auto& named : testModels())
    compare(named, false);
  for (const auto& named : coordinateModels())
    compare(named, true);
  // Different code, not the same path twice: fused multiply-adds round differently.
  EXPECT_GT(worst, 0.0);
  std::cout << "largest relative difference between the paths: " << worst << std::endl;
}

}  // namespace
