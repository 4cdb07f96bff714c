// Building models: Model::AddBody chains of 10 to 10,000 bodies and URDF
// chains of 1,000 and 5,000 links. Each reports the time per body, which
// stays flat when building is linear in the model's size.
#include <benchmark/benchmark.h>
#include <rbdl/addons/urdfreader/urdfreader.h>
#include <rbdl/rbdl.h>

#include <string>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

namespace {

/// A chain of n revolute bodies, each 0.1 m from its parent.
Model buildChain(unsigned int n) {
  Model model;
  const Body body(1., Vector3d(0., 0., 0.05), Vector3d(0.01, 0.01, 0.001));
  for (unsigned int i = 0; i < n; ++i)
    model.AppendBody(Xtrans(Vector3d(0., 0., i == 0 ? 0. : 0.1)), Joint(JointTypeRevoluteY), body,
                     "link" + std::to_string(i + 1));
  return model;
}

/// The same chain as URDF text.
std::string chainUrdf(unsigned int n) {
  std::string xml = "<robot name=\"chain\"><link name=\"l0\"/>";
  for (unsigned int i = 1; i <= n; ++i) {
    const std::string link = "l" + std::to_string(i), parent = "l" + std::to_string(i - 1);
    xml += "<link name=\"" + link +
           "\"><inertial><origin xyz=\"0 0 0.05\"/><mass value=\"1\"/><inertia ixx=\"0.01\" "
           "ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.001\"/></inertial></link><joint "
           "name=\"j" +
           std::to_string(i) + "\" type=\"continuous\"><parent link=\"" + parent +
           "\"/><child link=\"" + link +
           "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/></joint>";
  }
  return xml + "</robot>";
}

/// Reports the mean time per body (s) of each iteration.
void reportPerBody(benchmark::State& state, unsigned int bodies) {
  state.counters["time_per_body"] = benchmark::Counter(
      bodies, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_AddBodyChain(benchmark::State& state) {
  const unsigned int n = static_cast<unsigned int>(state.range(0));
  for (auto _ : state) {
    Model model = buildChain(n);
    benchmark::DoNotOptimize(model.dof_count);
  }
  reportPerBody(state, n);
}
BENCHMARK(BM_AddBodyChain)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

void BM_UrdfChain(benchmark::State& state) {
  const unsigned int n = static_cast<unsigned int>(state.range(0));
  const std::string xml = chainUrdf(n);
  for (auto _ : state) {
    Model model;
    Addons::URDFReadFromString(xml.c_str(), &model, false);
    benchmark::DoNotOptimize(model.dof_count);
  }
  reportPerBody(state, n);
}
BENCHMARK(BM_UrdfChain)->Arg(1000)->Arg(5000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
