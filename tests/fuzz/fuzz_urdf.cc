// libFuzzer harness for URDFReadFromString. Any input must either build a
// model or raise an Errors::RBDLError; anything else (a crash, another
// exception, a sanitizer report, a leak, a hang) is a finding.
#include <rbdl/addons/urdfreader/urdfreader.h>
#include <rbdl/rbdl.h>

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = [] {
    RigidBodyDynamics::Addons::SetURDFWarningHandler([](const std::string&) {});
    return true;
  }();
  (void)quiet;
  const std::string xml(reinterpret_cast<const char*>(data), size);
  for (bool floating_base : {false, true}) {
    RigidBodyDynamics::Model model;
    try {
      RigidBodyDynamics::Addons::URDFReadFromString(xml.c_str(), &model, floating_base);
    } catch (const RigidBodyDynamics::Errors::RBDLError&) {
      continue;
    }
    // A model that was accepted must also evaluate.
    RigidBodyDynamics::Math::VectorNd q = RigidBodyDynamics::Math::VectorNd::Zero(model.q_size);
    for (unsigned int i = 1; i < model.mJoints.size(); ++i)
      if (model.mJoints[i].mJointType == RigidBodyDynamics::JointTypeSpherical)
        q[model.multdof3_w_index[i]] = 1.;
    const RigidBodyDynamics::Math::VectorNd v =
        RigidBodyDynamics::Math::VectorNd::Zero(model.qdot_size);
    RigidBodyDynamics::Math::VectorNd out(model.qdot_size);
    RigidBodyDynamics::InverseDynamics(model, q, v, v, out);
    // ... and give finite numbers: the reader refuses magnitudes that overflow.
    RigidBodyDynamics::Math::MatrixNd H =
        RigidBodyDynamics::Math::MatrixNd::Zero(model.qdot_size, model.qdot_size);
    RigidBodyDynamics::CompositeRigidBodyAlgorithm(model, q, H);
    if (!out.allFinite() || !H.allFinite()) std::abort();
  }
  return 0;
}
