// Sinew: selection of the instruction set the double algorithms run on.
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "instruction_set_dispatch.h"
#include "rbdl/rbdl_errors.h"

namespace RigidBodyDynamics {
namespace {

bool cpuHasAvx2Fma() {
#if SINEW_HAS_AVX2_FMA_PATH
  // Needed when called from a static initialiser, before libgcc's own.
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

/// The CPU's best path, or the one SINEW_INSTRUCTION_SET names. Runs once at
/// load, where it cannot throw: a value it cannot honour is reported on
/// standard error.
InstructionSet initialInstructionSet() {
  const InstructionSet best = cpuHasAvx2Fma() ? InstructionSet::Avx2Fma : InstructionSet::Baseline;
  const char* requested = std::getenv("SINEW_INSTRUCTION_SET");
  if (requested == nullptr || *requested == '\0') return best;
  for (InstructionSet set : {InstructionSet::Baseline, InstructionSet::Avx2Fma}) {
    if (std::strcmp(requested, GetInstructionSetName(set)) != 0) continue;
    if (IsInstructionSetAvailable(set)) return set;
    std::cerr << "Sinew: SINEW_INSTRUCTION_SET=" << requested
              << ": this library or CPU has no such path; using " << GetInstructionSetName(best)
              << std::endl;
    return best;
  }
  std::cerr << "Sinew: SINEW_INSTRUCTION_SET=" << requested
            << " is not one of baseline, avx2-fma; using " << GetInstructionSetName(best)
            << std::endl;
  return best;
}

}  // namespace

namespace Internal {
std::atomic<int> selected_instruction_set{static_cast<int>(initialInstructionSet())};
}  // namespace Internal

InstructionSet GetInstructionSet() {
  return static_cast<InstructionSet>(
      Internal::selected_instruction_set.load(std::memory_order_relaxed));
}

bool IsInstructionSetAvailable(InstructionSet set) {
  switch (set) {
    case InstructionSet::Baseline:
      return true;
    case InstructionSet::Avx2Fma:
      return cpuHasAvx2Fma();
  }
  return false;
}

void SetInstructionSet(InstructionSet set) {
  if (!IsInstructionSetAvailable(set))
    throw Errors::RBDLInvalidParameterError(
        std::string("SetInstructionSet: the ") + GetInstructionSetName(set) +
        " path is not available (" +
        (SINEW_HAS_AVX2_FMA_PATH ? "this CPU lacks AVX2 or FMA"
                                 : "the library was built without it: not x86-64, its flags "
                                   "already include AVX2, or a sanitizer build") +
        ")");
  Internal::selected_instruction_set.store(static_cast<int>(set), std::memory_order_relaxed);
}

const char* GetInstructionSetName(InstructionSet set) {
  switch (set) {
    case InstructionSet::Baseline:
      return "baseline";
    case InstructionSet::Avx2Fma:
      return "avx2-fma";
  }
  return "unknown";
}

}  // namespace RigidBodyDynamics
