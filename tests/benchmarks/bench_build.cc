// Building models of 10 to 10,000 bodies: Model::AddBody chains alone, the
// same with a Data for them, and URDF chains read from text with their Data.
// Each reports the time per body, which stays flat when building is linear
// in the model's size.
//
// By default freed memory stays in the process (glibc's mallopt), so that
// every size runs on memory it touched before, as the small sizes do anyway.
// With --return-memory glibc returns the arrays of the large sizes to the
// system after each iteration, and those sizes also pay the kernel's
// first-touch page faults on every build: a cost proportional to the bytes
// per body, set by the machine.
#include <benchmark/benchmark.h>
#include <rbdl/addons/urdfreader/urdfreader.h>
#include <rbdl/rbdl.h>

#include <string>

#ifdef __GLIBC__
#include <malloc.h>
#endif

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

int main(int argc, char** argv) {
  bool return_memory = false;
  int kept = 1;
  for (int k = 1; k < argc; ++k) {
    if (std::string(argv[k]) == "--return-memory")
      return_memory = true;
    else
      argv[kept++] = argv[k];
  }
  argc = kept;
#ifdef __GLIBC__
  if (!return_memory) {
    // Heap, not mmap, for blocks up to glibc's 32 MiB limit, and no trimming.
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
  }
#else
  (void)return_memory;
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
