// rbdl-urdf-inspect: what Sinew makes of a URDF file.
//   rbdl-urdf-inspect [--floating-base] [--json] [--verbose] [--help] [--version] FILE.urdf
// Prints the body hierarchy, one line per degree of freedom (q index, joint,
// type, axis), body origins and the centre of mass at q = 0; --json prints
// the same as one JSON object (numbers that are not finite as null). Exit
// status 0 on success, 1 on a model error, 2 on a usage error.
#include <rbdl/addons/urdfreader/urdfreader.h>
#include <rbdl/rbdl.h>

#include "sinew_cli.h"

#include <cmath>
#include <limits>

#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

namespace {

std::string jsonString(const std::string& s) {
  std::ostringstream out;
  out << '"';
  for (char c : s) {
    if (c == '"' || c == '\\')
      out << '\\' << c;
    else if (c == '\n')
      out << "\\n";
    else if (static_cast<unsigned char>(c) < 0x20)
      out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
    else
      out << c;
  }
  out << '"';
  return out.str();
}

/// A JSON number, or null for inf and NaN (which JSON cannot represent).
std::string jsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  std::ostringstream out;
  out << std::setprecision(12) << value;
  return out.str();
}

std::string jsonVector(const Vector3d& v) {
  return "[" + jsonNumber(v[0]) + ", " + jsonNumber(v[1]) + ", " + jsonNumber(v[2]) + "]";
}

std::string axisText(const SpatialVector& axis) {
  std::ostringstream out;
  out << std::setprecision(6) << "(" << axis[0] << ", " << axis[1] << ", " << axis[2] << "; "
      << axis[3] << ", " << axis[4] << ", " << axis[5] << ")";
  return out.str();
}

struct Dof {
  unsigned int q_index;
  std::string body, joint_type;
  SpatialVector axis;
};

std::vector<Dof> dofsOf(const Model& model) {
  std::vector<Dof> dofs;
  for (unsigned int i = 1; i < model.mBodies.size(); ++i) {
    const Joint& joint = model.mJoints[i];
    // Virtual bodies of emulated joints take the name of the body they lead to.
    unsigned int named = i;
    while (model.mBodies[named].mIsVirtual && model.mu[named].size() == 1)
      named = model.mu[named][0];
    const unsigned int count = joint.mJointType == JointTypeCustom
                                   ? model.mCustomJoints[joint.custom_joint_index]->mDoFCount
                                   : joint.mDoFCount;
    for (unsigned int k = 0; k < count; ++k) {
      SpatialVector axis = joint.mJointAxes[k];
      if (joint.mJointType == JointTypeSpherical) axis = SpatialVector::Zero(), axis[k] = 1.;
      dofs.push_back(
          Dof{joint.q_index + k, model.GetBodyName(named), JointMap[joint.mJointType].name, axis});
    }
  }
  return dofs;
}

/// Prints what Sinew makes of `file`; returns the exit status. Throws on model errors.
int inspect(const std::string& file, bool floating_base, bool json, bool verbose) {
  Model model;
  Addons::URDFModelInfo info;
  Addons::SetURDFWarningHandler(
      [](const std::string& w) { std::cerr << "warning: " << w << "\n"; });
  Addons::URDFReadFromFile(file.c_str(), &model, floating_base, verbose && !json, &info);
  VectorNd q = VectorNd::Zero(model.q_size);
  for (unsigned int i = 1; i < model.mJoints.size(); ++i)
    if (model.mJoints[i].mJointType == JointTypeSpherical) q[model.multdof3_w_index[i]] = 1.;
  // Links welded to the world (a fixed root, its fixed children) are merged into
  // body 0, which the centre of mass leaves out: it is the movable bodies'.
  double mass = 0., movable_mass = 0.;
  const double world_mass = model.mBodies[0].mMass;
  Vector3d com = Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  const VectorNd qdot = VectorNd::Zero(model.qdot_size);
  for (unsigned int i = 1; i < model.mBodies.size(); ++i)
    movable_mass += model.mBodies[i].mMass;
  const bool has_movable_mass = movable_mass > 0.;
  if (has_movable_mass) Utils::CalcCenterOfMass(model, q, qdot, NULL, mass, com);
  const std::vector<Dof> dofs = dofsOf(model);

  if (json) {
    std::cout << "{\n  \"robot\": " << jsonString(info.robot_name)
              << ",\n  \"file\": " << jsonString(file)
              << ",\n  \"floating_base\": " << (floating_base ? "true" : "false")
              << ",\n  \"q_size\": " << model.q_size << ",\n  \"qdot_size\": " << model.qdot_size
              << ",\n  \"movable_bodies\": " << model.mBodies.size() - 1
              << ",\n  \"fixed_bodies\": " << model.mFixedBodies.size()
              << ",\n  \"total_mass_kg\": " << jsonNumber(mass)
              << ",\n  \"mass_fixed_to_world_kg\": " << jsonNumber(world_mass)
              << ",\n  \"center_of_mass_at_zero_m\": "
              << (has_movable_mass ? jsonVector(com) : std::string("null")) << ",\n  \"dofs\": [";
    for (size_t k = 0; k < dofs.size(); ++k) {
      const SpatialVector& a = dofs[k].axis;
      std::cout << (k ? "," : "") << "\n    {\"q_index\": " << dofs[k].q_index
                << ", \"body\": " << jsonString(dofs[k].body)
                << ", \"joint_type\": " << jsonString(dofs[k].joint_type) << ", \"axis\": ["
                << jsonNumber(a[0]) << ", " << jsonNumber(a[1]) << ", " << jsonNumber(a[2]) << ", "
                << jsonNumber(a[3]) << ", " << jsonNumber(a[4]) << ", " << jsonNumber(a[5]) << "]}";
    }
    std::cout << "\n  ],\n  \"bodies\": [";
    bool first = true;
    for (unsigned int id = 1; id < model.mBodies.size(); ++id) {
      const std::string name = model.GetBodyName(id);
      if (name.empty()) continue;
      std::cout << (first ? "" : ",") << "\n    {\"name\": " << jsonString(name)
                << ", \"id\": " << id
                << ", \"parent\": " << jsonString(model.GetBodyName(model.GetParentBodyId(id)))
                << ", \"mass_kg\": " << jsonNumber(model.mBodies[id].mMass)
                << ", \"origin_at_zero_m\": "
                << jsonVector(CalcBodyToBaseCoordinates(model, q, id, Vector3d::Zero())) << "}";
      first = false;
    }
    for (unsigned int f = 0; f < model.mFixedBodies.size(); ++f) {
      const unsigned int id = model.fixed_body_discriminator + f;
      std::cout << (first ? "" : ",") << "\n    {\"name\": " << jsonString(model.GetBodyName(id))
                << ", \"id\": " << id << ", \"fixed_to\": "
                << jsonString(model.GetBodyName(model.mFixedBodies[f].mMovableParent))
                << ", \"origin_at_zero_m\": "
                << jsonVector(CalcBodyToBaseCoordinates(model, q, id, Vector3d::Zero())) << "}";
      first = false;
    }
    std::cout << "\n  ],\n  \"warnings\": [";
    for (size_t k = 0; k < info.warnings.size(); ++k)
      std::cout << (k ? ", " : "") << jsonString(info.warnings[k]);
    std::cout << "]\n}\n";
    return 0;
  }

  std::cout << "robot '" << info.robot_name << "' from " << file
            << (floating_base ? " (floating base)" : "") << "\nq_size " << model.q_size
            << ", qdot_size " << model.qdot_size << ", " << model.mBodies.size() - 1
            << " movable bodies, " << model.mFixedBodies.size()
            << " fixed bodies\n\nBody hierarchy:\n"
            << Utils::GetModelHierarchy(model) << "\nDegrees of freedom:\n";
  std::cout << "  q   body                         joint type       axis (angular; linear)\n";
  for (const Dof& d : dofs)
    std::cout << std::setw(3) << d.q_index << "   " << std::left << std::setw(28) << d.body << " "
              << std::setw(16) << d.joint_type << std::right << " " << axisText(d.axis) << "\n";
  std::cout << "\nBody origins at q = 0 (base coordinates, m):\n"
            << Utils::GetNamedBodyOriginsOverview(model);
  if (has_movable_mass)
    std::cout << "\nTotal mass " << mass << " kg, centre of mass at q = 0: " << com.transpose()
              << " m\n";
  else
    std::cout << "\nNo movable mass: no centre of mass\n";
  if (world_mass > 0.) std::cout << "Mass fixed to the world " << world_mass << " kg\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  bool floating_base = false, json = false, verbose = false;
  std::string file;
  CLI::App app("What Sinew makes of a URDF file: bodies, degrees of freedom, origins, mass.",
               "rbdl-urdf-inspect");
  sinew::cli::addCommonOptions(app);
  app.add_flag("--floating-base", floating_base, "give the root link a floating base");
  app.add_flag("--json", json, "print one JSON object");
  app.add_flag("--verbose", verbose, "print the reader's steps");
  app.add_option("file", file, "the URDF file")->required();
  if (const int status = sinew::cli::parse(app, argc, argv); status >= 0) return status;
  // Nothing a file can contain may end the program by an exception.
  try {
    return inspect(file, floating_base, json, verbose);
  } catch (const std::exception& e) {
    std::cerr << "rbdl-urdf-inspect: error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "rbdl-urdf-inspect: error: unknown exception\n";
  }
  return 1;
}
