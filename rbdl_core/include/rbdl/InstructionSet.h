/// @file
/// Sinew addition: the instruction set the double algorithms run on.
///
/// A library built without SINEW_NATIVE_ARCH (the default, as a Debian
/// package is) compiles the double forms of InverseDynamics,
/// NonlinearEffects, CompositeRigidBodyAlgorithm, ForwardDynamics,
/// CalcMInvTimesTau, InverseDynamicsDerivatives and ForwardDynamicsDerivatives
/// twice on x86-64: once for the library's flags and once for AVX2 + FMA. At
/// load time it picks AVX2 + FMA when the CPU has both, unless the environment
/// variable SINEW_INSTRUCTION_SET is `baseline`. The two paths run the same
/// source; fused multiply-adds round differently, so results agree to a few
/// units in the last place, not bit for bit.
#ifndef RBDL_INSTRUCTION_SET_H
#define RBDL_INSTRUCTION_SET_H

#include "rbdl/rbdl_config.h"

namespace RigidBodyDynamics {

/// A compiled path of the double algorithms.
enum class InstructionSet {
  /// Compiled for the library's own flags: SSE2 in a default x86-64 build,
  /// the build machine's instruction set with SINEW_NATIVE_ARCH.
  Baseline = 0,
  /// Compiled for AVX2 + FMA (x86-64 builds without SINEW_NATIVE_ARCH).
  Avx2Fma = 1
};

/// The path the double algorithms take now.
RBDL_DLLAPI InstructionSet GetInstructionSet();

/// True when the library has the path and this CPU can run it.
RBDL_DLLAPI bool IsInstructionSetAvailable(InstructionSet set);

/// Selects the path of all later calls, from any thread (for comparisons and
/// tests; calls already running finish on their path). Throws
/// Errors::RBDLInvalidParameterError naming the path when it is not available.
RBDL_DLLAPI void SetInstructionSet(InstructionSet set);

/// "baseline" or "avx2-fma", the values SINEW_INSTRUCTION_SET takes.
RBDL_DLLAPI const char* GetInstructionSetName(InstructionSet set);

}  // namespace RigidBodyDynamics

#endif
