// An RBDL 3.3-style program using the URDF reader add-on's header as RBDL
// declares it (URDFReadFromFile, URDFReadFromString and the partial reads with
// RBDL's signatures and default arguments); it must compile against the
// installed Sinew unchanged. argv[1] is a URDF file of a fixed-base arm whose
// chain runs from panda_link0 to panda_link8. ctest checks its last line.
#include <rbdl/addons/urdfreader/urdfreader.h>
#include <rbdl/rbdl.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

int main(int argc, char* argv[]) {
  if (argc != 2) {
    std::cerr << "usage: rbdl_compat_urdfreader robot.urdf" << std::endl;
    return 2;
  }
  Model* fixed = new Model();
  if (!Addons::URDFReadFromFile(argv[1], fixed, false)) return 1;
  Model* floating = new Model();
  if (!Addons::URDFReadFromFile(argv[1], floating, true, false)) return 1;

  std::ifstream file(argv[1]);
  std::stringstream text;
  text << file.rdbuf();
  const std::string xml = text.str();
  Model* fromString = new Model();
  if (!Addons::URDFReadFromString(xml.c_str(), fromString, false)) return 1;
  Model* fromStringFloating = new Model();
  if (!Addons::URDFReadFromString(xml.c_str(), fromStringFloating, true, false)) return 1;

  std::vector<std::string> tips(1, "panda_link8");
  Model* chain = new Model();
  if (!Addons::PartialURDFReadFromFile(argv[1], chain, "panda_link0", tips, false)) return 1;
  Model* chainFromString = new Model();
  if (!Addons::PartialURDFReadFromString(xml.c_str(), chainFromString, "panda_link0", tips, false,
                                         false))
    return 1;

  VectorNd q = VectorNd::Zero(fixed->q_size), qd = VectorNd::Zero(fixed->qdot_size);
  VectorNd tau = VectorNd::Zero(fixed->qdot_size), qdd = VectorNd::Zero(fixed->qdot_size);
  ForwardDynamics(*fixed, q, qd, tau, qdd);
  unsigned int tcp = fixed->GetBodyId("panda_link7");
  Vector3d tip = CalcBodyToBaseCoordinates(*fixed, q, tcp, Vector3d::Zero(), true);

  std::cout << "fixed q_size " << fixed->q_size << ", floating q_size " << floating->q_size
            << ", chain q_size " << chain->q_size << ", link7 at " << tip.transpose() << std::endl;
  bool ok = floating->q_size == fixed->q_size + 7 && floating->qdot_size == fixed->qdot_size + 6 &&
            fromString->q_size == fixed->q_size && fromStringFloating->q_size == floating->q_size &&
            chain->q_size == 7 && chainFromString->q_size == 7 && fixed->q_size >= 7 &&
            floating->gravity == Vector3d(0., 0., -9.81) && qdd.allFinite() && tip.allFinite();
  delete fixed;
  delete floating;
  delete fromString;
  delete fromStringFloating;
  delete chain;
  delete chainFromString;
  if (!ok) return 1;
  std::cout << "rbdl-compat-urdfreader: ok" << std::endl;
  return 0;
}
