// RBDL 3.3 program including only <rbdl/rbdl_errors.h>: RBDL's exception
// hierarchy, caught through its base classes.
#include <rbdl/rbdl_errors.h>

#include <iostream>

using namespace RigidBodyDynamics::Errors;

int main() {
  int caught = 0;
  try {
    throw RBDLInvalidParameterError("bad parameter");
  } catch (RBDLError& e) {
    caught += std::string(e.what()) == "bad parameter";
  }
  try {
    throw RBDLSizeMismatchError("bad size");
  } catch (std::exception& e) {
    caught += std::string(e.what()) == "bad size";
  }
  try {
    throw RBDLFileParseError("bad file");
  } catch (RBDLError& e) {
    caught += std::string(e.what()) == "bad file";
  }
  RBDLDofMismatchError dof("dof");
  RBDLMissingImplementationError missing("missing");
  RBDLInvalidFileError file("file");
  if (caught != 3 || std::string(dof.what()) != "dof" || std::string(missing.what()) != "missing" ||
      std::string(file.what()) != "file")
    return 1;
  std::cout << "rbdl/rbdl_errors.h: ok" << std::endl;
  return 0;
}
