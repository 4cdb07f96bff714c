// Prints, as one JSON object, what the C++ library computes on the shared
// URDF models (and for a torque muscle) at deterministic states, together with
// those states. tests/python/test_reference.py computes the same through the
// Python module and compares. Usage: sinew-python-reference MODELS_DIR
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <rbdl/rbdl.h>
#include <rbdl/rbdl_config.h>
#ifdef RBDL_BUILD_ADDON_URDFREADER
#include <rbdl/addons/urdfreader/urdfreader.h>
#endif
#ifdef RBDL_BUILD_ADDON_MUSCLE
#include <rbdl/addons/muscle/muscle.h>
#endif

using namespace RigidBodyDynamics;
using namespace RigidBodyDynamics::Math;

namespace {

/// Writes numbers with 17 significant digits, so that they read back exactly.
class Json {
 public:
  void key(const std::string& name) {
    comma();
    out_ << '"' << name << "\": ";
    fresh_ = true;
  }
  void number(double value) {
    comma();
    if (std::isfinite(value)) {
      char buffer[32];
      std::snprintf(buffer, sizeof(buffer), "%.17g", value);
      out_ << buffer;
    } else {
      out_ << "null";
    }
  }
  void text(const std::string& value) {
    comma();
    out_ << '"';
    for (const char c : value) {
      if (c == '"' || c == '\\') {
        out_ << '\\' << c;
      } else if (static_cast<unsigned char>(c) < 0x20) {
        char buffer[8];
        std::snprintf(buffer, sizeof(buffer), "\\u%04x",
                      static_cast<unsigned>(static_cast<unsigned char>(c)));
        out_ << buffer;
      } else {
        out_ << c;
      }
    }
    out_ << '"';
  }
  void vector(const Eigen::Ref<const Eigen::VectorXd>& v) {
    begin('[');
    for (Eigen::Index i = 0; i < v.size(); ++i)
      number(v[i]);
    end(']');
  }
  /// Row by row, as numpy reads nested lists.
  void matrix(const Eigen::Ref<const Eigen::MatrixXd>& m) {
    begin('[');
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      vector(m.row(i).transpose());
    end(']');
  }
  void begin(char bracket) {
    comma();
    out_ << bracket;
    fresh_ = true;
  }
  void end(char bracket) {
    out_ << bracket;
    fresh_ = false;
  }
  std::string str() const { return out_.str(); }

 private:
  void comma() {
    if (!fresh_) out_ << ", ";
    fresh_ = false;
  }
  std::ostringstream out_;
  bool fresh_ = true;
};

/// A deterministic state away from singular configurations; quaternions of
/// spherical joints are normalised.
void stateOf(const Model& model, VectorNd& q, VectorNd& qdot, VectorNd& qddot, VectorNd& tau) {
  q.resize(model.q_size);
  qdot.resize(model.qdot_size);
  qddot.resize(model.qdot_size);
  tau.resize(model.qdot_size);
  for (unsigned int i = 0; i < model.q_size; ++i)
    q[i] = 0.3 * std::sin(1.7 * i + 0.4);
  for (unsigned int i = 0; i < model.qdot_size; ++i) {
    qdot[i] = 0.5 * std::cos(1.3 * i);
    qddot[i] = 0.2 * std::sin(0.9 * i + 0.1);
    tau[i] = 2. * std::sin(0.7 * i + 1.);
  }
  for (unsigned int id = 1; id < model.mJoints.size(); ++id) {
    if (model.mJoints[id].mJointType != JointTypeSpherical) continue;
    Quaternion quat = model.GetQuaternion(id, q);
    quat /= quat.norm();
    model.SetQuaternion(id, quat, q);
  }
}

void modelEntry(Json& json, const std::string& dir, const std::string& name, bool floating) {
#ifdef RBDL_BUILD_ADDON_URDFREADER
  Model model;
  Addons::URDFReadFromFile((dir + "/" + name + ".urdf").c_str(), &model, floating);
  VectorNd q, qdot, qddot, tau;
  stateOf(model, q, qdot, qddot, tau);
  const unsigned int n = model.qdot_size;
  const unsigned int body = static_cast<unsigned int>(model.mBodies.size()) - 1;
  const Vector3d point(0.1, -0.2, 0.3);

  json.begin('{');
  json.key("name");
  json.text(name);
  json.key("floating_base");
  json.text(floating ? "true" : "false");
  json.key("q_size");
  json.number(model.q_size);
  json.key("qdot_size");
  json.number(n);
  json.key("q");
  json.vector(q);
  json.key("qdot");
  json.vector(qdot);
  json.key("qddot");
  json.vector(qddot);
  json.key("tau");
  json.vector(tau);
  json.key("body_id");
  json.number(body);
  json.key("point");
  json.vector(point);

  VectorNd result(n);
  ForwardDynamics(model, q, qdot, tau, result);
  json.key("forward_dynamics");
  json.vector(result);
  InverseDynamics(model, q, qdot, qddot, result);
  json.key("inverse_dynamics");
  json.vector(result);
  NonlinearEffects(model, q, qdot, result);
  json.key("nonlinear_effects");
  json.vector(result);
  CalcMInvTimesTau(model, q, tau, result);
  json.key("minv_times_tau");
  json.vector(result);
  MatrixNd H = MatrixNd::Zero(n, n);
  CompositeRigidBodyAlgorithm(model, q, H);
  json.key("crba");
  json.matrix(H);
  MatrixNd G = MatrixNd::Zero(3, n);
  CalcPointJacobian(model, q, body, point, G);
  json.key("point_jacobian");
  json.matrix(G);
  MatrixNd G6 = MatrixNd::Zero(6, n);
  CalcBodySpatialJacobian(model, q, body, G6);
  json.key("body_spatial_jacobian");
  json.matrix(G6);
  json.key("body_to_base");
  json.vector(CalcBodyToBaseCoordinates(model, q, body, point));
  json.key("world_orientation");
  json.matrix(CalcBodyWorldOrientation(model, q, body));
  json.key("point_velocity");
  json.vector(CalcPointVelocity(model, q, qdot, body, point));
  json.key("point_acceleration");
  json.vector(CalcPointAcceleration(model, q, qdot, qddot, body, point));
  double mass = 0.;
  Vector3d com, com_velocity, angular_momentum;
  Utils::CalcCenterOfMass(model, q, qdot, nullptr, mass, com, &com_velocity, nullptr,
                          &angular_momentum);
  json.key("mass");
  json.number(mass);
  json.key("com");
  json.vector(com);
  json.key("com_velocity");
  json.vector(com_velocity);
  json.key("angular_momentum");
  json.vector(angular_momentum);
  json.key("kinetic_energy");
  json.number(Utils::CalcKineticEnergy(model, q, qdot));
  json.key("potential_energy");
  json.number(Utils::CalcPotentialEnergy(model, q));

  if (name == "planar_human12") {
    // Standing on heel (x and z) and toe (z), as tests/core/test_constraints.cc.
    const unsigned int foot = model.GetBodyId("foot");
    ConstraintSet cs;
    cs.AddContactConstraint(foot, Vector3d(-0.05, 0., -0.08), Vector3d(1., 0., 0.), "heel");
    cs.AddContactConstraint(foot, Vector3d(-0.05, 0., -0.08), Vector3d(0., 0., 1.), "heel");
    cs.AddContactConstraint(foot, Vector3d(0.2, 0., -0.08), Vector3d(0., 0., 1.), "toe");
    cs.Bind(model);
    ForwardDynamicsConstraintsDirect(model, q, qdot, tau, cs, result);
    json.key("contact_qddot");
    json.vector(result);
    json.key("contact_force");
    json.vector(cs.force);
    MatrixNd Gc = MatrixNd::Zero(cs.size(), n);
    CalcConstraintsJacobian(model, q, cs, Gc);
    json.key("contact_jacobian");
    json.matrix(Gc);
  }
  json.end('}');
#else
  (void)json;
  (void)dir;
  (void)name;
  (void)floating;
#endif
}

void muscleEntry(Json& json) {
#ifdef RBDL_BUILD_ADDON_MUSCLE
  using namespace RigidBodyDynamics::Addons::Muscle;
  SubjectInformation subject{GenderSet::Male, AgeGroupSet::Young18To25, 1.72, 81.7};
  Millard2016TorqueMuscle hip(DataSet::Gymnast, subject, Gymnast::HipExtension, 0.0, -1.0, 1.0,
                              "hip ext");
  json.begin('{');
  json.key("samples");
  json.begin('[');
  for (int k = 0; k < 7; ++k) {
    const double angle = -1.0 + 0.4 * k, velocity = 0.8 * std::sin(k), activation = 0.1 + 0.12 * k;
    TorqueMuscleInfo info;
    hip.calcTorqueMuscleInfo(angle, velocity, activation, info);
    json.begin('{');
    json.key("angle");
    json.number(angle);
    json.key("velocity");
    json.number(velocity);
    json.key("activation");
    json.number(activation);
    json.key("torque");
    json.number(hip.calcJointTorque(angle, velocity, activation));
    json.key("DjointTorque_DjointAngle");
    json.number(info.DjointTorque_DjointAngle);
    json.key("DjointTorque_DjointAngularVelocity");
    json.number(info.DjointTorque_DjointAngularVelocity);
    json.key("fiberPassiveTorqueAngleMultiplier");
    json.number(info.fiberPassiveTorqueAngleMultiplier);
    json.end('}');
  }
  json.end(']');
  json.end('}');
#else
  (void)json;
#endif
}

/// The two-link arm that test_errors.py builds the same way.
Model twoLinkArm() {
  Model model;
  const Body link(1., Vector3d(0.5, 0., 0.), Vector3d(0.01, 0.05, 0.05));
  const unsigned int a =
      model.AddBody(0, Xtrans(Vector3d::Zero()), Joint(JointTypeRevoluteZ), link, "a");
  model.AddBody(a, Xtrans(Vector3d(1., 0., 0.)), Joint(JointTypeRevoluteZ), link, "b");
  return model;
}

/// The message of the RBDLError that `call` throws.
template <typename Call>
void errorEntry(Json& json, const char* name, Call call) {
  std::string message = "no exception";
  try {
    call();
  } catch (const Errors::RBDLError& e) {
    message = e.what();
  }
  json.key(name);
  json.text(message);
}

void errorEntries(Json& json) {
  json.begin('{');
  errorEntry(json, "forward_dynamics_qdot_size", [] {
    Model model = twoLinkArm();
    VectorNd q = VectorNd::Zero(2), qdot = VectorNd::Zero(1), tau = VectorNd::Zero(2), qddot(2);
    ForwardDynamics(model, q, qdot, tau, qddot);
  });
  errorEntry(json, "forward_dynamics_nan", [] {
    Model model = twoLinkArm();
    VectorNd q = VectorNd::Zero(2), qdot = VectorNd::Zero(2), tau = VectorNd::Zero(2), qddot(2);
    q[1] = std::nan("");
    ForwardDynamics(model, q, qdot, tau, qddot);
  });
  errorEntry(json, "get_quaternion", [] {
    Model model = twoLinkArm();
    model.GetQuaternion(1, VectorNd::Zero(2));
  });
  errorEntry(json, "add_body_unknown_parent", [] {
    Model model = twoLinkArm();
    model.AddBody(99, Xtrans(Vector3d::Zero()), Joint(JointTypeRevoluteZ),
                  Body(1., Vector3d(0.5, 0., 0.), Vector3d(0.01, 0.05, 0.05)), "c");
  });
  errorEntry(json, "unknown_body_point", [] {
    Model model = twoLinkArm();
    CalcBodyToBaseCoordinates(model, VectorNd::Zero(2), 7, Vector3d::Zero());
  });
  errorEntry(json, "unbound_constraint_set", [] {
    Model model = twoLinkArm();
    ConstraintSet cs;
    cs.AddContactConstraint(2, Vector3d(1., 0., 0.), Vector3d(0., 1., 0.), "tip");
    VectorNd q = VectorNd::Zero(2), qddot(2);
    ForwardDynamicsConstraintsDirect(model, q, q, q, cs, qddot);
  });
  errorEntry(json, "sparse_multiply_without_x", [] {
    Model model = twoLinkArm();
    MatrixNd L = MatrixNd::Identity(2, 2);
    SparseMultiplyHx(model, L);
  });
#ifdef RBDL_BUILD_ADDON_URDFREADER
  errorEntry(json, "urdf_missing_file", [] {
    Model model;
    Addons::URDFReadFromFile("/nonexistent/sinew/model.urdf", &model, false);
  });
  errorEntry(json, "urdf_malformed", [] {
    Model model;
    Addons::URDFReadFromString("<robot name=\"r\"><link name=\"a\"></robot>", &model, false);
  });
#endif
#ifdef RBDL_BUILD_ADDON_MUSCLE
  errorEntry(json, "muscle_sign", [] {
    using namespace RigidBodyDynamics::Addons::Muscle;
    SubjectInformation subject{GenderSet::Male, AgeGroupSet::Young18To25, 1.72, 81.7};
    Millard2016TorqueMuscle(DataSet::Gymnast, subject, Gymnast::HipExtension, 0., 2., 1., "hip");
  });
#endif
  json.end('}');
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: sinew-python-reference MODELS_DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  Json json;
  json.begin('{');
  json.key("models");
  json.begin('[');
  const std::pair<const char*, bool> models[] = {
      {"planar_human12", false}, {"panda", false}, {"solo12", true}, {"anymal_c", true}};
  // Warnings of the published models (e.g. ANYmal C's singular inertias) are expected here.
#ifdef RBDL_BUILD_ADDON_URDFREADER
  Addons::SetURDFWarningHandler(nullptr);
#endif
  for (const auto& entry : models) {
    if (!std::ifstream(dir + "/" + entry.first + ".urdf")) continue;
    modelEntry(json, dir, entry.first, entry.second);
  }
  json.end(']');
#ifdef RBDL_BUILD_ADDON_MUSCLE
  json.key("muscle");
  muscleEntry(json);
#endif
  json.key("errors");
  errorEntries(json);
  json.end('}');
  std::cout << json.str() << std::endl;
  return 0;
}
