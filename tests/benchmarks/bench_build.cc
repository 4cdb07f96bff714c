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

/// Times build(n), which returns the model, and a Data for it when with_data.
template <typename Build>
void timeBuilding(benchmark::State& state, bool with_data, const Build& build) {
  const unsigned int n = static_cast<unsigned int>(state.range(0));
  for (auto _ : state) {
    Model model = build(n);
    benchmark::DoNotOptimize(model.dof_count);
    if (!with_data) continue;
    Data data(model);
    benchmark::DoNotOptimize(data.v.data());
  }
  reportPerBody(state, n);
}

/// Chains of 10, 100, 1,000 and 10,000 bodies.
void chainSizes(benchmark::internal::Benchmark* b) {
  b->RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMicrosecond);
}

void BM_AddBodyChain(benchmark::State& state) {
  timeBuilding(state, false, buildChain);
}
BENCHMARK(BM_AddBodyChain)->Apply(chainSizes);

/// The model and a Data for it, as a program that uses the model makes them.
void BM_ModelAndDataChain(benchmark::State& state) {
  timeBuilding(state, true, buildChain);
}
BENCHMARK(BM_ModelAndDataChain)->Apply(chainSizes);

/// Reading a URDF chain (parsing included) and making a Data for the model.
void BM_UrdfChainAndData(benchmark::State& state) {
  const std::string xml = chainUrdf(static_cast<unsigned int>(state.range(0)));
  timeBuilding(state, true, [&xml](unsigned int) {
    Model model;
    Addons::URDFReadFromString(xml.c_str(), &model, false);
    return model;
  });
}
BENCHMARK(BM_UrdfChainAndData)->Apply(chainSizes);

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
