// Sinew: the log buffer, at global scope as RBDL has it.
#include "rbdl/Logging.h"

std::ostringstream LogOutput;

void ClearLogOutput() {
  LogOutput.str("");
  LogOutput.clear();
}
