// The lift OCP's right-hand side and its Jacobian (lift/lift_ocp.h), per case
// and phase, at an interior node of the naive initial guess (lift-model.md §7.7):
// what every RKF45 stage of a lift-study iteration evaluates.
//   sinew-bench-lift [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <string>

#include "lift/lift_ocp.h"

using namespace sinew::lift;
using RigidBodyDynamics::Math::MatrixNd;
using RigidBodyDynamics::Math::VectorNd;

namespace {

void run(benchmark::State& state, Case which, int phase, bool jacobian) {
  LiftOcpSettings settings;
  settings.which = which;
  settings.intervals = {3, 3, 3};
  LiftShootingSystem system(which, settings.intervals);
  sinew::ocp::MultipleShootingProblem problem(system, liftPhases(settings));
  const sinew::ocp::ShootingTrajectory guess = liftInitialGuess(problem, system.model());
  const size_t node = static_cast<size_t>(3 * phase + 1);
  const VectorNd x = guess.states[node], u = guess.controls[node];
  VectorNd xdot;
  MatrixNd A, B;
  for (auto _ : state) {
    if (jacobian)
      system.dynamicsJacobian(phase, x, u, xdot, A, B);
    else
      system.dynamics(phase, x, u, xdot);
    benchmark::DoNotOptimize(xdot.data());
    benchmark::DoNotOptimize(A.data());
    benchmark::ClobberMemory();
  }
}

void registerAll() {
  const char* phases[3] = {"bend", "load", "lift"};
  for (bool jacobian : {false, true})
    for (Case which : {Case::HumanOnly, Case::WithExo})
      for (int phase = 0; phase < 3; ++phase)
        benchmark::RegisterBenchmark(
            (std::string(jacobian ? "LiftDynamicsJacobian/" : "LiftDynamics/") +
             (which == Case::HumanOnly ? "human/" : "exo/") + phases[phase])
                .c_str(),
            [which, phase, jacobian](benchmark::State& st) { run(st, which, phase, jacobian); });
}

}  // namespace

int main(int argc, char** argv) {
  registerAll();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
