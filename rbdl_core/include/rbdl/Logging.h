/// @file
/// RBDL's logging facility. LOG writes into LogOutput only when the code is
/// compiled with RBDL_ENABLE_LOGGING; otherwise the macros are no-ops.
#ifndef RBDL_LOGGING_H
#define RBDL_LOGGING_H

#include <iostream>
#include <sstream>

#include "rbdl/rbdl_config.h"

namespace RigidBodyDynamics {
class LoggingGuard;

/// Buffer that receives the log output while logging is enabled.
extern RBDL_DLLAPI std::ostringstream LogOutput;
/// Empties LogOutput.
extern RBDL_DLLAPI void ClearLogOutput();

/// Empties LogOutput and, given a target stream, redirects LOG output there
/// for the lifetime of the guard.
class RBDL_DLLAPI LoggingGuard {
 public:
  /// Empties LogOutput (without redirecting it).
  LoggingGuard() {
    LogOutput.str("");
    LogOutput.clear();
    old_buffer = LogOutput.rdbuf();
  }
  /// Empties LogOutput and redirects it to target while the guard lives.
  explicit LoggingGuard(std::ostream& target) {
    LogOutput.str("");
    LogOutput.clear();
    old_buffer = LogOutput.rdbuf();
    LogOutput.std::ios::rdbuf(target.rdbuf());
  }
  ~LoggingGuard() { LogOutput.std::ios::rdbuf(old_buffer); }
  LoggingGuard(const LoggingGuard&) = delete;
  LoggingGuard& operator=(const LoggingGuard&) = delete;

 private:
  std::streambuf* old_buffer;
};

}  // namespace RigidBodyDynamics

#if defined(RBDL_ENABLE_LOGGING)
/// The log stream: `LOG << ...` writes into LogOutput.
#define LOG RigidBodyDynamics::LogOutput
/// Declares a LoggingGuard for the enclosing scope (empties LogOutput).
#define SUPPRESS_LOGGING RigidBodyDynamics::LoggingGuard _nolog
#else
/// The log stream; without RBDL_ENABLE_LOGGING, `LOG << ...` does nothing.
#define LOG \
  if (false) RigidBodyDynamics::LogOutput
/// Without RBDL_ENABLE_LOGGING: nothing.
#define SUPPRESS_LOGGING
#endif

#endif
