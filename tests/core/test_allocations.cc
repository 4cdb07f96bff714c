// No heap allocation inside ABA, RNEA, CRBA, kinematics and Jacobians once
// Model and Data exist. malloc is replaced to count allocations (glibc only;
// not built with the sanitizers, which replace malloc themselves).
#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include <rbdl/Derivatives.h>

#include "test_helpers.h"

#ifdef RBDL_BUILD_ADDON_MUSCLE
#include <rbdl/addons/muscle/muscle.h>
#endif

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
std::atomic<long long> allocated_bytes{0};  // requested, summed over the allocations

}  // namespace

// Eigen allocates with malloc and the standard library with operator new,
// which glibc's operator new forwards to malloc: counting malloc sees both.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* malloc(std::size_t size) {
  if (counting) ++allocations, allocated_bytes += static_cast<long long>(size);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  if (counting) ++allocations, allocated_bytes += static_cast<long long>(count * size);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  if (counting) ++allocations, allocated_bytes += static_cast<long long>(size);
  return __libc_realloc(p, size);
}
}

using namespace sinew_test;

namespace {

/// Number of heap allocations made by f.
template <typename F>
long countAllocations(F&& f) {
  allocations = 0;
  allocated_bytes = 0;
  counting = true;
  f();
  counting = false;
  return allocations;
}

/// Bytes requested from the heap by f (summed, freed memory included).
template <typename F>
long long countAllocatedBytes(F&& f) {
  countAllocations(f);
  return allocated_bytes;
}

TEST(Allocations, AnalyticDerivativesDoNotAllocate) {
  TreeOptions options;
  options.floating_base = true;
  options.bodies = 10;
  options.kinds = {JointKind::RevoluteX, JointKind::Revolute,  JointKind::Prismatic,
                   JointKind::Spherical, JointKind::Emulated3, JointKind::Fixed};
  const Model model = randomTree(29, options);
  const unsigned int n = model.qdot_size;
  std::mt19937 rng(2);
  const VectorNd q = randomQ(model, rng), qd = randomVector(n, rng), tau = randomVector(n, rng);
  std::vector<SpatialVector> f_ext(model.mBodies.size(), SpatialVector(1., 2., 3., 4., 5., 6.));
  VectorNd qdd(n);
  MatrixNd d_dq = MatrixNd::Zero(n, n), d_dqd = d_dq, d_dtau = d_dq;
  Data data(model);
  // The first call of each sizes the work arrays it uses (Data leaves them
  // empty); later calls allocate nothing.
  EXPECT_GT(countAllocations(
                [&] { InverseDynamicsDerivatives(model, data, q, qd, tau, d_dq, d_dqd, &f_ext); }),
            0);
  EXPECT_EQ(0, countAllocations([&] {
              InverseDynamicsDerivatives(model, data, q, qd, tau, d_dq, d_dqd, &f_ext);
            }));
  EXPECT_EQ(2, countAllocations([&] {  // H and dtau_dqdot
              ForwardDynamicsDerivatives(model, data, q, qd, tau, qdd, d_dq, d_dqd, d_dtau, &f_ext);
            }));
  EXPECT_EQ(0, countAllocations([&] {
              ForwardDynamicsDerivatives(model, data, q, qd, tau, qdd, d_dq, d_dqd, d_dtau, &f_ext);
            }));
  EXPECT_EQ(0, countAllocations([&] {
              InverseDynamicsDerivatives(model, data, q, qd, tau, d_dq, d_dqd, &f_ext);
            }));
}

TEST(Allocations, BuildingAModelAndItsDataTakesLinearMemory) {
  // Building a 10,000-body chain and a Data for it requests a bounded number
  // of bytes per body from the heap, growth of the model's arrays included.
  // AddBody leaves the Model's own state to its first use, and a Data leaves
  // the derivative work arrays (two of them n x n, 800 MB each here) to the
  // first derivative call.
  const unsigned int bodies = 10000;
  const Body link(1., Vector3d(0., 0., 0.05), Vector3d(0.01, 0.01, 0.001));
  std::vector<std::string> names;
  for (unsigned int i = 1; i <= bodies; ++i)
    names.push_back("link" + std::to_string(i));
  Model model;
  const long long building = countAllocatedBytes([&] {
    for (unsigned int i = 0; i < bodies; ++i)
      model.AppendBody(Xtrans(Vector3d(0., 0., 0.1)), Joint(JointTypeRevoluteY), link, names[i]);
  });
  EXPECT_EQ(model.dof_count, bodies);
  EXPECT_LT(building / bodies, 4000) << building << " bytes";
  std::unique_ptr<Data> data;
  const long long sizing = countAllocatedBytes([&] { data.reset(new Data(model)); });
  EXPECT_LT(sizing / bodies, 3000) << sizing << " bytes";
  EXPECT_EQ(data->derivative_work.H.size(), 0);
  EXPECT_EQ(data->derivative_work.dtau_dqdot.size(), 0);
  EXPECT_TRUE(data->derivative_work.v.empty());
}

TEST(Allocations, AlgorithmsDoNotAllocate) {
  TreeOptions options;
  options.floating_base = true;
  options.bodies = 12;
  Model model = randomTree(23, options);
  std::mt19937 rng(1);
  const VectorNd q = randomQ(model, rng), qd = randomVector(model.qdot_size, rng),
                 tau = randomVector(model.qdot_size, rng);
  VectorNd qdd(model.qdot_size), out(model.qdot_size);
  MatrixNd H = MatrixNd::Zero(model.qdot_size, model.qdot_size);
  MatrixNd G3 = MatrixNd::Zero(3, model.qdot_size), G6 = MatrixNd::Zero(6, model.qdot_size);
  std::vector<SpatialVector> f_ext(model.mBodies.size(), SpatialVector(1., 2., 3., 4., 5., 6.));
  Data data(model);
  const Model& cmodel = model;
  const unsigned int body = static_cast<unsigned int>(model.mBodies.size()) - 1;
  const unsigned int fixed = model.mFixedBodies.empty() ? body : model.fixed_body_discriminator;
  const Vector3d p(0.1, 0.2, 0.3);
  Vector3d sink3 = Vector3d::Zero();
  SpatialVector sink6 = SpatialVector::Zero();

  EXPECT_EQ(0, countAllocations([&] { ForwardDynamics(cmodel, data, q, qd, tau, qdd); }));
  EXPECT_EQ(0, countAllocations([&] { ForwardDynamics(cmodel, data, q, qd, tau, qdd, &f_ext); }));
  EXPECT_EQ(0, countAllocations([&] { InverseDynamics(cmodel, data, q, qd, qdd, out); }));
  EXPECT_EQ(0, countAllocations([&] { InverseDynamics(cmodel, data, q, qd, qdd, out, &f_ext); }));
  EXPECT_EQ(0, countAllocations([&] { NonlinearEffects(cmodel, data, q, qd, out); }));
  EXPECT_EQ(0, countAllocations([&] { CompositeRigidBodyAlgorithm(cmodel, data, q, H); }));
  EXPECT_EQ(0, countAllocations([&] { CalcMInvTimesTau(cmodel, data, q, tau, out); }));
  EXPECT_EQ(0, countAllocations([&] { UpdateKinematics(cmodel, data, q, qd, qdd); }));
  EXPECT_EQ(0, countAllocations([&] { CalcPointJacobian(cmodel, data, q, fixed, p, G3); }));
  EXPECT_EQ(0, countAllocations([&] { CalcPointJacobian6D(cmodel, data, q, body, p, G6); }));
  EXPECT_EQ(0, countAllocations([&] { CalcBodySpatialJacobian(cmodel, data, q, body, G6); }));
  EXPECT_EQ(
      0, countAllocations([&] { sink3 += CalcBodyToBaseCoordinates(cmodel, data, q, fixed, p); }));
  EXPECT_EQ(0,
            countAllocations([&] { sink6 += CalcPointVelocity6D(cmodel, data, q, qd, body, p); }));
  EXPECT_EQ(0, countAllocations(
                   [&] { sink6 += CalcPointAcceleration6D(cmodel, data, q, qd, qdd, body, p); }));
  // The RBDL-style forms on the Model's own state. AddBody leaves its
  // DoF-sized members to the first call (so that building is linear), which
  // sizes them once; from then on nothing is allocated.
  EXPECT_GT(countAllocations([&] { ForwardDynamics(model, q, qd, tau, qdd); }), 0);
  EXPECT_EQ(0, countAllocations([&] { ForwardDynamics(model, q, qd, tau, qdd); }));
  EXPECT_EQ(0, countAllocations([&] { InverseDynamics(model, q, qd, qdd, out); }));
  EXPECT_EQ(0, countAllocations([&] { CompositeRigidBodyAlgorithm(model, q, H); }));
  EXPECT_EQ(0, countAllocations([&] { CalcPointJacobian(model, q, body, p, G3); }));
  EXPECT_EQ(0, countAllocations([&] { UpdateKinematicsCustom(model, &q, &qd, &qdd); }));
  EXPECT_TRUE(sink3.allFinite() && sink6.allFinite());
  // The counter itself works.
  EXPECT_GT(countAllocations([&] {
              VectorNd tmp = VectorNd::Zero(100);
              sink3[0] += tmp[3];
            }),
            0);
  EXPECT_GT(countAllocations([&] {
              std::vector<int> tmp(10, 1);
              sink3[0] += tmp[3];
            }),
            0);
  // It also sees allocations made inside the library when that is a shared libsinew.so (whose
  // malloc calls bind to this executable's): Model::AddBody (Model.cc) grows the model's vectors.
  Model grown;
  const Joint revolute(JointTypeRevoluteZ);
  const Body link(1., Vector3d(0.5, 0., 0.), Vector3d(0.1, 0.1, 0.1));
  EXPECT_GT(countAllocations([&] { grown.AddBody(0, Xtrans(Vector3d::Zero()), revolute, link); }),
            0);
}

}  // namespace

namespace {
#ifdef RBDL_BUILD_ADDON_MUSCLE
TEST(Allocations, MuscleCurvesAndTorquesDoNotAllocate) {
  using namespace RigidBodyDynamics::Addons::Muscle;
  const SubjectInformation subject{GenderSet::Male, AgeGroupSet::Young18To25, 1.72, 81.7};
  const Millard2016TorqueMuscle m(DataSet::Gymnast, subject, Gymnast::HipExtension, 0., -1., 1.,
                                  "hip");
  double sink = m.calcJointTorque(-1., 0., 0.5);  // builds the curves once
  TorqueMuscleInfo info;
  const auto& curve = m.getTorqueAngularVelocityCurve();
  EXPECT_EQ(0, countAllocations([&] {
              for (double x = -1.2; x < 1.2; x += 0.01)
                sink +=
                    curve.calcValue(x) + curve.calcDerivative(x, 1) + curve.calcDerivative(x, 2);
            }));
  EXPECT_EQ(0, countAllocations([&] { sink += m.calcJointTorque(-1.2, 2.0, 0.7); }));
  m.calcTorqueMuscleInfo(-1.2, 2.0, 0.7, info);  // sizes info.fittingInfo once
  EXPECT_EQ(0, countAllocations([&] { m.calcTorqueMuscleInfo(-1.2, 2.0, 0.7, info); }));
  EXPECT_TRUE(std::isfinite(sink + info.jointTorque));
}
#endif

}  // namespace
