// The chains the model-building benchmark (bench_build.cc) and the callgrind
// driver build: n revolute bodies, each 0.1 m below its parent, as Model::AppendBody
// calls and as URDF text.
#ifndef SINEW_BENCHMARKS_CHAINS_H
#define SINEW_BENCHMARKS_CHAINS_H

#include <rbdl/rbdl.h>

#include <string>

namespace sinew_bench {

/// A chain of n revolute-y bodies named link1 ... linkn, each 0.1 m from its parent.
inline RigidBodyDynamics::Model buildChain(unsigned int n) {
  using namespace RigidBodyDynamics;
  using namespace RigidBodyDynamics::Math;
  Model model;
  const Body body(1., Vector3d(0., 0., 0.05), Vector3d(0.01, 0.01, 0.001));
  for (unsigned int i = 0; i < n; ++i)
    model.AppendBody(Xtrans(Vector3d(0., 0., i == 0 ? 0. : 0.1)), Joint(JointTypeRevoluteY), body,
                     "link" + std::to_string(i + 1));
  return model;
}

/// The same chain as URDF text (links l0 ... ln, l0 the fixed base).
inline std::string chainUrdf(unsigned int n) {
  std::string xml = "<robot name=\"chain\"><link name=\"l0\"/>";
  for (unsigned int i = 1; i <= n; ++i) {
    const std::string link = "l" + std::to_string(i), parent = "l" + std::to_string(i - 1);
    xml += "<link name=\"" + link +
           "\"><inertial><origin xyz=\"0 0 0.05\"/><mass value=\"1\"/><inertia ixx=\"0.01\" "
           "ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.001\"/></inertial></link><joint "
           "name=\"j" +
           std::to_string(i) + "\" type=\"continuous\"><parent link=\"" + parent +
           "\"/><child link=\"" + link +
           "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/></joint>";
  }
  return xml + "</robot>";
}

}  // namespace sinew_bench

#endif
