/// @file
/// RBDL's logging facility. LOG writes into LogOutput only when the code is
/// compiled with RBDL_ENABLE_LOGGING; otherwise the macros are no-ops.
///
/// LogOutput, ClearLogOutput() and LoggingGuard are at global scope, where
/// RBDL 3.3 declares them, so that RBDL programs calling ClearLogOutput()
/// unqualified compile; RigidBodyDynamics:: names them too.
#ifndef RBDL_LOGGING_H
#define RBDL_LOGGING_H

#include <iostream>
#include <sstream>

#include "rbdl/rbdl_config.h"

class LoggingGuard;

/// Buffer that receives the log output while logging is enabled.
extern RBDL_DLLAPI std::ostringstream LogOutput;
/// Empties LogOutput.
RBDL_DLLAPI void ClearLogOutput();

/// Keeps the log output produced during its lifetime out of LogOutput: on
/// destruction LogOutput holds again what it held on construction (RBDL's
/// semantics). Given a target stream, the output of its lifetime goes there.
class RBDL_DLLAPI LoggingGuard {
 public:
  /// Remembers LogOutput's content; output during the guard's life is dropped.
  LoggingGuard() : old_buffer(nullptr) { log_backup << LogOutput.str(); }
  /// Remembers LogOutput's content and sends output to target meanwhile.
  explicit LoggingGuard(std::ostream& target) : old_buffer(nullptr) {
    log_backup << LogOutput.str();
    old_buffer = LogOutput.std::ios::rdbuf(target.rdbuf());
  }
  /// Restores LogOutput's stream buffer and content.
  ~LoggingGuard() {
    if (old_buffer != nullptr) LogOutput.std::ios::rdbuf(old_buffer);
    LogOutput.str(log_backup.str());
    LogOutput.clear();
    LogOutput.seekp(0, std::ios::end);
  }
  LoggingGuard(const LoggingGuard&) = delete;
  LoggingGuard& operator=(const LoggingGuard&) = delete;

 private:
  std::ostringstream log_backup;
  std::streambuf* old_buffer;
};

namespace RigidBodyDynamics {
// Sinew's earlier qualified spellings keep working.
using ::ClearLogOutput;
using ::LoggingGuard;
using ::LogOutput;
}  // namespace RigidBodyDynamics

#if defined(RBDL_ENABLE_LOGGING)
/// The log stream: `LOG << ...` writes into LogOutput.
#define LOG ::LogOutput
/// Declares a LoggingGuard for the enclosing scope.
#define SUPPRESS_LOGGING ::LoggingGuard _nolog
#else
/// The log stream; without RBDL_ENABLE_LOGGING, `LOG << ...` does nothing.
#define LOG \
  if (false) ::LogOutput
/// Without RBDL_ENABLE_LOGGING: nothing.
#define SUPPRESS_LOGGING
#endif

#endif
