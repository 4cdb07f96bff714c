// Building models of 10 to 10,000 bodies: Model::AddBody chains alone, the
// same with a Data for them, and URDF chains read from text with their Data.
// Each reports the time per body, which stays flat when building is linear
// in the model's size.
#include <benchmark/benchmark.h>
#include <rbdl/addons/urdfreader/urdfreader.h>
#include <rbdl/rbdl.h>

#include <string>

#include "chains.h"

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;
using sinew_bench::buildChain;
using sinew_bench::chainUrdf;

namespace {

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
BENCHMARK(BM_AddBodyChain)->RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMicrosecond);

/// The model and a Data for it, as a program that uses the model makes them.
void BM_ModelAndDataChain(benchmark::State& state) {
  const unsigned int n = static_cast<unsigned int>(state.range(0));
  for (auto _ : state) {
    Model model = buildChain(n);
    Data data(model);
    benchmark::DoNotOptimize(data.v.data());
  }
  reportPerBody(state, n);
}
BENCHMARK(BM_ModelAndDataChain)
    ->RangeMultiplier(10)
    ->Range(10, 10000)
    ->Unit(benchmark::kMicrosecond);

/// Reading a URDF chain (parsing included) and making a Data for the model.
void BM_UrdfChainAndData(benchmark::State& state) {
  const unsigned int n = static_cast<unsigned int>(state.range(0));
  const std::string xml = chainUrdf(n);
  for (auto _ : state) {
    Model model;
    Addons::URDFReadFromString(xml.c_str(), &model, false);
    Data data(model);
    benchmark::DoNotOptimize(data.v.data());
  }
  reportPerBody(state, n);
}
BENCHMARK(BM_UrdfChainAndData)
    ->RangeMultiplier(10)
    ->Range(10, 10000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
