// Model -> URDF (see urdf_writer.h).
#include "lift/urdf_writer.h"

#include <rbdl/rbdl_errors.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace sinew {
namespace lift {

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

namespace {

void writeVector(std::ostream& out, double x, double y, double z) {
  out << x << ' ' << y << ' ' << z;
}

/// URDF's origin of a child frame: position in the parent and roll-pitch-yaw
/// of the child's axes (R = Rz(yaw) Ry(pitch) Rx(roll)); RBDL's E maps parent
/// coordinates to child coordinates, so the child's axes are E^T.
void writeOrigin(std::ostream& out, const SpatialTransform& X) {
  const Matrix3d R = X.E.transpose();
  const double pitch = std::asin(std::max(-1., std::min(1., -R(2, 0))));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  out << "<origin xyz=\"";
  writeVector(out, X.r[0], X.r[1], X.r[2]);
  out << "\" rpy=\"";
  writeVector(out, roll, pitch, yaw);
  out << "\"/>";
}

void writeLink(std::ostream& out, const std::string& name, const Body& body) {
  out << "  <link name=\"" << name << "\">\n";
  if (body.mMass > 0.) {
    const Matrix3d& I = body.mInertia;
    out << "    <inertial>\n      <origin xyz=\"";
    writeVector(out, body.mCenterOfMass[0], body.mCenterOfMass[1], body.mCenterOfMass[2]);
    out << "\" rpy=\"0 0 0\"/>\n      <mass value=\"" << body.mMass << "\"/>\n"
        << "      <inertia ixx=\"" << I(0, 0) << "\" ixy=\"" << I(0, 1) << "\" ixz=\"" << I(0, 2)
        << "\" iyy=\"" << I(1, 1) << "\" iyz=\"" << I(1, 2) << "\" izz=\"" << I(2, 2)
        << "\"/>\n    </inertial>\n";
  }
  out << "  </link>\n";
}

}  // namespace

std::string modelToUrdf(const Model& model, const std::string& robot_name) {
  const unsigned int body_count = static_cast<unsigned int>(model.mBodies.size());
  // Names: real bodies keep theirs; virtual bodies of an emulated multi-DoF
  // joint are named after the body that ends their chain.
  std::vector<std::string> names(body_count);
  names[0] = "world";
  for (unsigned int id = 1; id < body_count; ++id)
    names[id] = model.GetBodyName(id);
  for (unsigned int id = 1; id < body_count; ++id) {
    if (!names[id].empty()) continue;
    unsigned int end = id, steps = 0;
    while (names[end].empty() && model.mu[end].size() == 1)
      end = model.mu[end][0], ++steps;
    std::ostringstream name;
    name << (names[end].empty() ? "body" + std::to_string(id) : names[end]) << "_dof" << steps;
    names[id] = name.str();
  }

  std::ostringstream out;
  out << std::setprecision(17);
  out << "<?xml version=\"1.0\"?>\n<!-- Written by Sinew (examples/lift). -->\n"
      << "<robot name=\"" << robot_name << "\">\n";
  writeLink(out, names[0], Body());
  for (unsigned int id = 1; id < body_count; ++id) {
    const Joint& joint = model.mJoints[id];
    if (joint.mJointType == JointTypeCustom || joint.mDoFCount != 1) {
      throw Errors::RBDLMissingImplementationError(
          "modelToUrdf: the joint of body '" + names[id] +
          "' has no URDF equivalent (only single-axis revolute and prismatic joints)");
    }
    const SpatialVector& axis = joint.mJointAxes[0];
    const bool rotates = axis.head<3>().norm() > 0., translates = axis.tail<3>().norm() > 0.;
    if (rotates == translates)
      throw Errors::RBDLMissingImplementationError("modelToUrdf: the joint of body '" + names[id] +
                                                   "' is helical; URDF has no such joint");
    const Vector3d direction = rotates ? Vector3d(axis.head<3>()) : Vector3d(axis.tail<3>());
    writeLink(out, names[id], model.mBodies[id]);
    // Joint names carry the body id so a URDF reader that orders children by
    // joint name (urdfdom) rebuilds the bodies in this model's order.
    char prefix[16];
    std::snprintf(prefix, sizeof prefix, "j%03u_", id);
    out << "  <joint name=\"" << prefix << names[id] << "\" type=\""
        << (rotates ? "continuous" : "prismatic") << "\">\n    <parent link=\""
        << names[model.lambda[id]] << "\"/>\n    <child link=\"" << names[id] << "\"/>\n    ";
    writeOrigin(out, model.X_T[id]);
    out << "\n    <axis xyz=\"";
    writeVector(out, direction[0], direction[1], direction[2]);
    out << "\"/>\n";
    if (translates)
      out << "    <limit lower=\"-1e3\" upper=\"1e3\" effort=\"1e6\" velocity=\"1e3\"/>\n";
    out << "  </joint>\n";
  }
  for (size_t k = 0; k < model.mFixedBodies.size(); ++k) {
    const FixedBody& fixed = model.mFixedBodies[k];
    const unsigned int id = model.fixed_body_discriminator + static_cast<unsigned int>(k);
    std::string name = model.GetBodyName(id);
    if (name.empty()) name = "fixed" + std::to_string(k);
    writeLink(out, name, fixed.ToBody());
    out << "  <joint name=\"fixed_" << name << "\" type=\"fixed\">\n    <parent link=\""
        << names[fixed.mMovableParent] << "\"/>\n    <child link=\"" << name << "\"/>\n    ";
    writeOrigin(out, fixed.mParentTransform);
    out << "\n  </joint>\n";
  }
  out << "</robot>\n";
  return out.str();
}

void writeUrdf(const Model& model, const std::string& robot_name, const std::string& path) {
  const std::string text = modelToUrdf(model, robot_name);
  const std::string partial = path + ".partial";
  {
    std::ofstream file(partial);
    if (!(file << text))
      throw Errors::RBDLInvalidFileError("writeUrdf: cannot write '" + partial + "'");
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    std::remove(partial.c_str());
    throw Errors::RBDLInvalidFileError("writeUrdf: cannot rename '" + partial + "' to '" + path +
                                       "'");
  }
}

}  // namespace lift
}  // namespace sinew
