// RBDL 3.3 program including only <rbdl/Logging.h>: LogOutput,
// ClearLogOutput and LoggingGuard at global scope, as RBDL's tests use them.
#include <rbdl/Logging.h>

#include <iostream>

int main() {
  ClearLogOutput();
  LogOutput << "kept";
  {
    LoggingGuard guard;
    LogOutput << " dropped";
    LOG << "logged only with RBDL_ENABLE_LOGGING" << std::endl;
  }
  {
    SUPPRESS_LOGGING;
    LOG << "suppressed" << std::endl;
  }
  if (LogOutput.str() != "kept") {
    std::cerr << "LogOutput holds '" << LogOutput.str() << "'" << std::endl;
    return 1;
  }
  ClearLogOutput();
  if (!LogOutput.str().empty()) return 1;
  std::cout << "rbdl/Logging.h: ok" << std::endl;
  return 0;
}
