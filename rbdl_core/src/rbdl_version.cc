// Sinew: API version queries.
#include <iostream>
#include <sstream>

#include "rbdl/rbdl.h"

int rbdl_get_api_version() {
  return RBDL_API_VERSION;
}

void rbdl_check_api_version(int version) {
  const int major = (version & 0xff0000) >> 16;
  const int minor = (version & 0x00ff00) >> 8;
  const int api_major = (RBDL_API_VERSION & 0xff0000) >> 16;
  const int api_minor = (RBDL_API_VERSION & 0x00ff00) >> 8;
  if (major != api_major) {
    std::ostringstream msg;
    msg << "rbdl_check_api_version: the library implements RBDL API " << api_major << "."
        << api_minor << " but the headers used are of version " << major << "." << minor;
    throw RigidBodyDynamics::Errors::RBDLError(msg.str());
  }
  if (minor != api_minor)
    std::cerr << "Warning: the library implements RBDL API " << api_major << "." << api_minor
              << " but the headers used are of version " << major << "." << minor << std::endl;
}

void rbdl_print_version() {
  std::cout << "Sinew " << SINEW_VERSION_STRING << ", RBDL API version "
            << ((RBDL_API_VERSION & 0xff0000) >> 16) << "." << ((RBDL_API_VERSION & 0xff00) >> 8)
            << "." << (RBDL_API_VERSION & 0xff) << " (build type " << RBDL_BUILD_TYPE
            << ", instruction set "
            << RigidBodyDynamics::GetInstructionSetName(RigidBodyDynamics::GetInstructionSet())
            << ")" << std::endl;
}
