// RBDL 3.3 program including only <rbdl/rbdl.h>: the version functions the
// umbrella header declares (the rest is in tests/core/rbdl_compat_program.cc).
#include <rbdl/rbdl.h>

#include <iostream>

int main() {
  rbdl_check_api_version(RBDL_API_VERSION);
  rbdl_print_version();
  if (rbdl_get_api_version() != RBDL_API_VERSION) return 1;
  std::cout << "rbdl/rbdl.h: ok" << std::endl;
  return 0;
}
