// Sinew: building a Model.
#include "rbdl/Model.h"

#include <algorithm>
#include <atomic>
#include <sstream>

#include "rbdl/rbdl_errors.h"
#include "rbdl/rbdl_mathutils.h"

namespace RigidBodyDynamics {

using namespace Math;

namespace {

std::string describeBody(const std::string& name) {
  return name.empty() ? std::string("(unnamed body)") : "'" + name + "'";
}

void checkBody(const Body& body, const std::string& name) {
  // The stream is built only for an error: constructing one costs more than
  // the checks themselves.
  const auto fail = [&name](const auto& describe) {
    std::ostringstream msg;
    msg << "AddBody: body " << describeBody(name) << ": ";
    describe(msg);
    throw Errors::RBDLInvalidParameterError(msg.str());
  };
  if (!std::isfinite(body.mMass) || body.mMass < 0.)
    fail([&](std::ostream& msg) { msg << "mass must be finite and >= 0, got " << body.mMass; });
  if (!body.mCenterOfMass.allFinite())
    fail([&](std::ostream& msg) {
      msg << "centre of mass (" << body.mCenterOfMass.transpose() << ") is not finite";
    });
  if (!body.mInertia.allFinite()) fail([](std::ostream& msg) { msg << "inertia is not finite"; });
  const double scale = std::max(1.0, body.mInertia.cwiseAbs().maxCoeff());
  if ((body.mInertia - body.mInertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    fail([&](std::ostream& msg) { msg << "inertia is not symmetric:\n" << body.mInertia; });
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(body.mInertia, Eigen::EigenvaluesOnly);
  if (eig.eigenvalues().minCoeff() < -1e-12 * scale)
    fail([&](std::ostream& msg) {
      msg << "inertia about the centre of mass has a negative principal moment ("
          << eig.eigenvalues().transpose() << ")";
    });
}

void checkTransform(const SpatialTransform& X, const std::string& name) {
  if (!X.E.allFinite() || !X.r.allFinite())
    throw Errors::RBDLInvalidParameterError("AddBody: joint frame of body " + describeBody(name) +
                                            " is not finite");
  if (!(X.E * X.E.transpose()).isIdentity(1e-8))
    throw Errors::RBDLInvalidParameterError("AddBody: the rotation of the joint frame of body " +
                                            describeBody(name) + " is not orthonormal");
}

/// A structure revision no model has had before (see Model::structure_revision).
std::uint64_t newStructureRevision() {
  static std::atomic<std::uint64_t> last_revision{0};
  return ++last_revision;
}

}  // namespace

Model::Model() {
  lambda.push_back(0);
  lambda_q.push_back(0);
  mu.push_back(std::vector<unsigned int>());
  dof_count = 0;
  q_size = 0;
  qdot_size = 0;
  previously_added_body_id = 0;
  gravity = Vector3d(0., -9.81, 0.);
  mJoints.push_back(Joint());
  mJointUpdateOrder.push_back(0);
  joint_rotation_axis.push_back(Internal::unitRotationAxis(mJoints[0]));
  X_T.push_back(SpatialTransform());
  mFixedJointCount = 0;
  multdof3_w_index.push_back(0);
  I.push_back(SpatialRigidBodyInertia());
  fixed_body_discriminator = std::numeric_limits<unsigned int>::max() / 2;
  mBodies.push_back(Body());
  mBodyNameMap["ROOT"] = 0;
  structure_revision = newStructureRevision();
  // Like AddBody, the constructor leaves the Model's own state to its first
  // use, so that building a small model is not dominated by sizing it twice.
  model_revision = structure_revision;
  members_sized = false;
}

unsigned int Model::AddBody(const unsigned int parent_id, const SpatialTransform& joint_frame,
                            const Joint& joint, const Body& body, std::string body_name) {
  if (parent_id != 0 && !IsBodyId(parent_id)) {
    std::ostringstream msg;
    msg << "AddBody: parent id " << parent_id << " of body " << describeBody(body_name)
        << " is not a body of the model (" << mBodies.size() - 1 << " movable and "
        << mFixedBodies.size() << " fixed bodies)";
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  // One search of the name map: its result is also the insertion hint below
  // (the map is not changed in between), so a name costs one O(log n) walk.
  auto name_slot = mBodyNameMap.end();
  if (!body_name.empty()) {
    name_slot = mBodyNameMap.lower_bound(body_name);
    if (name_slot != mBodyNameMap.end() && name_slot->first == body_name)
      throw Errors::RBDLInvalidParameterError("AddBody: a body named '" + body_name +
                                              "' already exists");
  }
  checkBody(body, body_name);
  checkTransform(joint_frame, body_name);

  switch (joint.mJointType) {
    case JointTypeFixed:
      return AddBodyFixedJoint(parent_id, joint_frame, joint, body, body_name);
    case JointTypeUndefined:
      throw Errors::RBDLInvalidParameterError("AddBody: body " + describeBody(body_name) +
                                              " has a joint of type JointTypeUndefined");
    case JointTypeFloatingBase:
    case JointType1DoF:
    case JointType2DoF:
    case JointType3DoF:
    case JointType4DoF:
    case JointType5DoF:
    case JointType6DoF:
      return AddBodyMultiDofJoint(parent_id, joint_frame, joint, body, body_name);
    default:
      break;
  }
  if (joint.mJointType == JointTypeCustom &&
      (joint.custom_joint_index < 0 ||
       joint.custom_joint_index >= static_cast<int>(mCustomJoints.size())))
    throw Errors::RBDLInvalidParameterError(
        "AddBody: custom joint of body " + describeBody(body_name) +
        " has no custom joint object; add it with AddBodyCustomJoint");

  unsigned int movable_parent_id = parent_id;
  SpatialTransform movable_parent_transform;
  if (IsFixedBodyId(parent_id)) {
    const FixedBody& fbody = mFixedBodies[parent_id - fixed_body_discriminator];
    movable_parent_id = fbody.mMovableParent;
    movable_parent_transform = fbody.mParentTransform;
  }
  const unsigned int body_id = static_cast<unsigned int>(mBodies.size());
  if (body_id >= fixed_body_discriminator)
    throw Errors::RBDLInvalidParameterError("AddBody: too many bodies");

  lambda.push_back(movable_parent_id);
  mu.push_back(std::vector<unsigned int>());
  mu[movable_parent_id].push_back(body_id);
  mBodies.push_back(body);
  if (!body_name.empty()) mBodyNameMap.emplace_hint(name_slot, std::move(body_name), body_id);

  // Expanded parent array (1-based): the first DoF's parent is the last DoF of
  // the parent body's joint; within a joint each DoF follows the previous one.
  const unsigned int parent_last_dof =
      movable_parent_id == 0
          ? 0
          : mJoints[movable_parent_id].q_index + mJoints[movable_parent_id].mDoFCount;
  mJoints.push_back(joint);  // a Joint is some 300 bytes: copied once, in place
  Joint& new_joint = mJoints.back();
  new_joint.q_index = dof_count;
  const unsigned int dofs = new_joint.mDoFCount;
  for (unsigned int k = 0; k < dofs; ++k) {
    lambda_q.push_back(k == 0 ? parent_last_dof : new_joint.q_index + k);
    const int dof = static_cast<int>(new_joint.q_index + k);
    dof_chain_start.push_back(dof > 0 && Internal::parentDoF(lambda_q, dof) == dof - 1
                                  ? dof_chain_start[static_cast<size_t>(dof) - 1]
                                  : dof);
  }
  joint_rotation_axis.push_back(Internal::unitRotationAxis(new_joint));
  X_T.push_back(joint_frame * movable_parent_transform);
  I.push_back(SpatialRigidBodyInertia::createFromMassComInertiaC(body.mMass, body.mCenterOfMass,
                                                                 body.mInertia));
  dof_count += dofs;
  qdot_size += dofs;

  // The w components of all quaternions sit at the end of q, in joint order:
  // the new DoFs move those of the earlier spherical joints back by `dofs`.
  // Only the spherical joints are visited, so that adding a body costs O(1)
  // in the size of the model.
  if (dofs > 0)
    for (unsigned int i : spherical_joint_ids)
      multdof3_w_index[i] += dofs;
  multdof3_w_index.push_back(0);
  const unsigned int spherical_count = static_cast<unsigned int>(spherical_joint_ids.size());
  if (new_joint.mJointType == JointTypeSpherical) {
    multdof3_w_index[body_id] = dof_count + spherical_count;
    spherical_joint_ids.push_back(body_id);
  }
  q_size = dof_count + static_cast<unsigned int>(spherical_joint_ids.size());

  // Joint indices grouped by type, groups in order of first appearance: the
  // new joint goes after the last joint of its type (in O(1) when that is the
  // last entry, as in chains and in models read from URDF).
  auto same_type = std::find_if(
      mJointUpdateOrder.rbegin(), mJointUpdateOrder.rend(),
      [this, &new_joint](unsigned int i) { return mJoints[i].mJointType == new_joint.mJointType; });
  if (same_type == mJointUpdateOrder.rend())
    mJointUpdateOrder.push_back(body_id);
  else
    mJointUpdateOrder.insert(same_type.base(), body_id);

  previously_added_body_id = body_id;
  structure_revision = newStructureRevision();
  // The Model's own Data is sized once, on first use (Internal::checkData),
  // not here: growing its per-body arrays on every body would touch several
  // kilobytes of fresh memory per body.
  model_revision = structure_revision;
  members_sized = false;
  return body_id;
}

unsigned int Model::AddBodyFixedJoint(const unsigned int parent_id,
                                      const SpatialTransform& joint_frame, const Joint&,
                                      const Body& body, std::string body_name) {
  FixedBody fbody = FixedBody::CreateFromBody(body);
  fbody.mMovableParent = parent_id;
  fbody.mParentTransform = joint_frame;
  if (IsFixedBodyId(parent_id)) {
    const FixedBody& fixed_parent = mFixedBodies[parent_id - fixed_body_discriminator];
    fbody.mMovableParent = fixed_parent.mMovableParent;
    fbody.mParentTransform = joint_frame * fixed_parent.mParentTransform;
  }
  // The fixed body's inertia moves into its movable parent.
  Body& movable = mBodies[fbody.mMovableParent];
  const bool was_virtual = movable.mIsVirtual;
  movable.Join(fbody.mParentTransform, body);
  if (was_virtual && body.mMass == 0. && body.mInertia.isZero(0.)) movable.mIsVirtual = true;
  I[fbody.mMovableParent] = SpatialRigidBodyInertia::createFromMassComInertiaC(
      movable.mMass, movable.mCenterOfMass, movable.mInertia);

  mFixedBodies.push_back(fbody);
  const unsigned int fbody_id =
      fixed_body_discriminator + static_cast<unsigned int>(mFixedBodies.size()) - 1;
  if (fbody_id == std::numeric_limits<unsigned int>::max())
    throw Errors::RBDLInvalidParameterError("AddBody: too many fixed bodies");
  if (!body_name.empty()) mBodyNameMap[body_name] = fbody_id;
  ++mFixedJointCount;
  previously_added_body_id = fbody_id;
  structure_revision = newStructureRevision();
  // The Model's own Data keeps its layout (a fixed body adds no entries); if
  // it is sized, only the parent's composite inertia changes.
  model_revision = structure_revision;
  if (members_sized) Ic[fbody.mMovableParent] = I[fbody.mMovableParent];
  return fbody_id;
}

unsigned int Model::AddBodyMultiDofJoint(const unsigned int parent_id,
                                         const SpatialTransform& joint_frame, const Joint& joint,
                                         const Body& body, std::string body_name) {
  Body null_body(0., Vector3d(0., 0., 0.), Vector3d(0., 0., 0.));
  null_body.mIsVirtual = true;
  if (joint.mJointType == JointTypeFloatingBase) {
    const unsigned int translation_id =
        AddBody(parent_id, joint_frame, Joint(JointTypeTranslationXYZ), null_body);
    return AddBody(translation_id, SpatialTransform(), Joint(JointTypeSpherical), body, body_name);
  }
  // Emulated joint: one single-axis joint per axis, mass-less virtual bodies between.
  unsigned int current_parent = parent_id;
  for (unsigned int k = 0; k + 1 < joint.mDoFCount; ++k)
    current_parent = AddBody(current_parent, k == 0 ? joint_frame : SpatialTransform(),
                             Joint(joint.mJointAxes[k]), null_body);
  return AddBody(current_parent, joint.mDoFCount == 1 ? joint_frame : SpatialTransform(),
                 Joint(joint.mJointAxes[joint.mDoFCount - 1]), body, body_name);
}

unsigned int Model::AddBodySphericalJoint(const unsigned int parent_id,
                                          const SpatialTransform& joint_frame, const Joint& joint,
                                          const Body& body, std::string body_name) {
  if (joint.mJointType != JointTypeSpherical)
    throw Errors::RBDLInvalidParameterError("AddBodySphericalJoint: body " +
                                            describeBody(body_name) +
                                            " must have a joint of type JointTypeSpherical");
  return AddBody(parent_id, joint_frame, joint, body, body_name);
}

unsigned int Model::AppendBody(const SpatialTransform& joint_frame, const Joint& joint,
                               const Body& body, std::string body_name) {
  return AddBody(previously_added_body_id, joint_frame, joint, body, body_name);
}

unsigned int Model::AddBodyCustomJoint(const unsigned int parent_id,
                                       const SpatialTransform& joint_frame,
                                       CustomJoint* custom_joint, const Body& body,
                                       std::string body_name) {
  if (custom_joint == nullptr)
    throw Errors::RBDLInvalidParameterError("AddBodyCustomJoint: body " + describeBody(body_name) +
                                            ": custom_joint is NULL");
  if (custom_joint->mDoFCount < 1 || custom_joint->mDoFCount > 6 || custom_joint->S.rows() != 6 ||
      custom_joint->S.cols() != custom_joint->mDoFCount) {
    std::ostringstream msg;
    msg << "AddBodyCustomJoint: body " << describeBody(body_name)
        << ": the custom joint must set mDoFCount (1 to 6, got " << custom_joint->mDoFCount
        << ") and S (6 x mDoFCount, got " << custom_joint->S.rows() << " x "
        << custom_joint->S.cols() << ")";
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  Joint joint(JointTypeCustom, static_cast<int>(custom_joint->mDoFCount));
  joint.custom_joint_index = static_cast<int>(mCustomJoints.size());
  mCustomJoints.push_back(custom_joint);
  try {
    return AddBody(parent_id, joint_frame, joint, body, body_name);
  } catch (...) {
    mCustomJoints.pop_back();
    throw;
  }
}

std::string Model::GetBodyName(unsigned int body_id) const {
  for (const auto& entry : mBodyNameMap)
    if (entry.second == body_id) return entry.first;
  return "";
}

void Model::checkBodyId(unsigned int id, const char* function) const {
  if (id == 0 || IsBodyId(id)) return;
  std::ostringstream msg;
  msg << function << ": body id " << id << " is not a body of the model (" << mBodies.size() - 1
      << " movable bodies, " << mFixedBodies.size() << " fixed bodies)";
  throw Errors::RBDLInvalidParameterError(msg.str());
}

unsigned int Model::GetParentBodyId(unsigned int id) const {
  checkBodyId(id, "GetParentBodyId");
  if (IsFixedBodyId(id)) return mFixedBodies[id - fixed_body_discriminator].mMovableParent;
  unsigned int parent = lambda[id];
  while (parent != 0 && mBodies[parent].mIsVirtual)
    parent = lambda[parent];
  return parent;
}

namespace {
/// The first body of the chain of virtual bodies that ends at `id`.
unsigned int firstBodyOfEmulatedJoint(const Model& model, unsigned int id) {
  unsigned int child = id;
  unsigned int parent = model.lambda[id];
  while (parent != 0 && model.mBodies[parent].mIsVirtual) {
    child = parent;
    parent = model.lambda[child];
  }
  return child;
}
}  // namespace

SpatialTransform Model::GetJointFrame(unsigned int id) const {
  checkBodyId(id, "GetJointFrame");
  if (IsFixedBodyId(id)) return mFixedBodies[id - fixed_body_discriminator].mParentTransform;
  return X_T[firstBodyOfEmulatedJoint(*this, id)];
}

void Model::SetJointFrame(unsigned int id, const SpatialTransform& transform) {
  checkBodyId(id, "SetJointFrame");
  if (IsFixedBodyId(id))
    throw Errors::RBDLInvalidParameterError(
        "SetJointFrame: setting the parent transform of fixed body '" + GetBodyName(id) +
        "' is not supported");
  if (id == 0) throw Errors::RBDLInvalidParameterError("SetJointFrame: the root has no joint");
  X_T[firstBodyOfEmulatedJoint(*this, id)] = transform;
}

Quaternion Model::GetQuaternion(unsigned int i, const VectorNd& Q) const {
  if (i == 0 || i >= mJoints.size() || mJoints[i].mJointType != JointTypeSpherical) {
    std::ostringstream msg;
    msg << "GetQuaternion: body " << i << " has no spherical joint";
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  if (Q.size() != q_size) {
    std::ostringstream msg;
    msg << "GetQuaternion: Q has " << Q.size() << " entries, expected " << q_size
        << " (model.q_size)";
    throw Errors::RBDLSizeMismatchError(msg.str());
  }
  const unsigned int qi = mJoints[i].q_index;
  return Quaternion(Q[qi], Q[qi + 1], Q[qi + 2], Q[multdof3_w_index[i]]);
}

void Model::SetQuaternion(unsigned int i, const Quaternion& quat, VectorNd& Q) const {
  if (i == 0 || i >= mJoints.size() || mJoints[i].mJointType != JointTypeSpherical) {
    std::ostringstream msg;
    msg << "SetQuaternion: body " << i << " has no spherical joint";
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  if (Q.size() != q_size) {
    std::ostringstream msg;
    msg << "SetQuaternion: Q has " << Q.size() << " entries, expected " << q_size
        << " (model.q_size)";
    throw Errors::RBDLSizeMismatchError(msg.str());
  }
  const unsigned int qi = mJoints[i].q_index;
  Q[qi] = quat[0];
  Q[qi + 1] = quat[1];
  Q[qi + 2] = quat[2];
  Q[multdof3_w_index[i]] = quat[3];
}

void Model::UpdateInertiaMatrixForBody(const unsigned int id) {
  if (id == 0 || id >= mBodies.size()) {
    std::ostringstream msg;
    msg << "UpdateInertiaMatrixForBody: " << id
        << " is not a movable body id (fixed bodies are merged into their parent)";
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  checkBody(mBodies[id], GetBodyName(id));
  I[id] = SpatialRigidBodyInertia::createFromMassComInertiaC(
      mBodies[id].mMass, mBodies[id].mCenterOfMass, mBodies[id].mInertia);
  // An unsized Data takes Ic from I when it is sized.
  if (members_sized && id < Ic.size()) Ic[id] = I[id];
}

void Model::SetBodyMass(const unsigned int id, const double mass) {
  checkBodyId(id, "SetBodyMass");
  SetBodyInertialParameters(id, mass, id < mBodies.size() ? mBodies[id].mInertia : Matrix3d::Zero(),
                            id < mBodies.size() ? mBodies[id].mCenterOfMass : Vector3d::Zero());
}

void Model::SetBodyInertia(const unsigned int id, const Matrix3d& inertia) {
  checkBodyId(id, "SetBodyInertia");
  SetBodyInertialParameters(id, id < mBodies.size() ? mBodies[id].mMass : 0., inertia,
                            id < mBodies.size() ? mBodies[id].mCenterOfMass : Vector3d::Zero());
}

void Model::SetBodyCenterOfMass(const unsigned int id, const Vector3d& com) {
  checkBodyId(id, "SetBodyCenterOfMass");
  SetBodyInertialParameters(id, id < mBodies.size() ? mBodies[id].mMass : 0.,
                            id < mBodies.size() ? mBodies[id].mInertia : Matrix3d::Zero(), com);
}

void Model::SetBodyInertialParameters(const unsigned int id, const double mass,
                                      const Matrix3d& inertia, const Vector3d& com) {
  if (id == 0 || id >= mBodies.size()) {
    std::ostringstream msg;
    msg << "SetBodyInertialParameters: " << id
        << " is not a movable body id (fixed bodies are merged into their parent)";
    throw Errors::RBDLInvalidParameterError(msg.str());
  }
  const Body updated(mass, com, inertia);
  checkBody(updated, GetBodyName(id));
  const bool is_virtual = mBodies[id].mIsVirtual;
  mBodies[id] = updated;
  mBodies[id].mIsVirtual = is_virtual && mass == 0.;
  UpdateInertiaMatrixForBody(id);
}

}  // namespace RigidBodyDynamics
