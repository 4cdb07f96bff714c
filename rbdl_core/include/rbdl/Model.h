/// @file
/// The multibody model (RBDL 3.3 Model.h) and its Data.
///
/// Model/Data split: DataTpl<T> holds everything an algorithm writes (joint
/// transforms, velocities, accelerations, articulated inertias, ...), for a
/// scalar T. Model holds the topology and the inertial parameters and, for
/// RBDL compatibility, inherits one DataTpl<double>: RBDL code reads model.v,
/// model.X_base, ... as before once a call sized them (AddBody leaves that to
/// the first call), and the RBDL signatures f(Model&, ...) call f(model, model_as_data, ...).
/// Threads that share one Model each own a Data: f(const Model&, Data&, ...) writes only into it.
#ifndef RBDL_MODEL_H
#define RBDL_MODEL_H

#include <climits>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "rbdl/rbdl_math.h"
#include "rbdl/Body.h"
#include "rbdl/Joint.h"

namespace RigidBodyDynamics {

/// State written by the algorithms, for scalar type T (double, or an
/// automatic-differentiation scalar). All vectors are indexed by body id.
template <typename T>
struct DataTpl {
  typedef T Scalar;                                                     ///< The scalar type.
  typedef Math::SpatialVectorTpl<T> SpatialVector;                      ///< Spatial vector over T.
  typedef Math::SpatialMatrixTpl<T> SpatialMatrix;                      ///< Spatial matrix over T.
  typedef Math::SpatialTransformTpl<T> SpatialTransform;                ///< Transform over T.
  typedef Math::SpatialRigidBodyInertiaTpl<T> SpatialRigidBodyInertia;  ///< Inertia over T.
  typedef Math::Vector3Tpl<T> Vector3;                                  ///< 3-vector over T.
  typedef Math::Matrix3Tpl<T> Matrix3;                                  ///< 3x3 matrix over T.
  typedef Eigen::Matrix<T, 6, 3> Matrix63;                              ///< 6x3 matrix over T.
  typedef Math::VectorNTpl<T> VectorN;  ///< Dynamic-size vector over T.

  /// An empty Data; call resize(model) before use.
  DataTpl() = default;
  /// Sizes every member for `model` (allocates; the algorithms then do not,
  /// but for the first derivative call, which sizes derivative_work).
  explicit DataTpl(const Model& model) { resize(model); }
  /// Sizes every member for `model` and sets the motion subspaces S and
  /// multdof3_S of the built-in joints and the composite inertias Ic to I.
  /// Call it again after the model gains bodies.
  void resize(const Model& model);
  /// Sinew addition: Model::structure_revision of the model this Data was
  /// made for (0: never sized, e.g. default-constructed). Every Data-form
  /// function compares it with the model's in O(1) and refuses a Data of
  /// another model, or of the same model before it gained bodies.
  std::uint64_t model_revision = 0;
  /// Sinew addition: false while the members wait for resize(): Model::AddBody
  /// only marks the Model's own Data so (growing some thirty per-body arrays
  /// on every body would make building a large model memory-bound), and the
  /// algorithms size it, or a copy of it, once, on first use.
  bool members_sized = false;

  /// Spatial velocity of each body (body coordinates).
  std::vector<SpatialVector> v, a;
  /// @var a
  /// Spatial acceleration of each body (body coordinates): the true
  /// acceleration after UpdateKinematics (a[0] = 0); after InverseDynamics
  /// and ForwardDynamics it includes the fictitious base acceleration
  /// a[0] = [0; -gravity] (Featherstone section 5.3).

  /// Joint velocity S qdot of each joint (child coordinates).
  std::vector<SpatialVector> v_J, c_J;
  /// @var c_J
  /// Joint bias acceleration dS/dt qdot of each joint (child coordinates).

  /// Motion subspace of 1-DoF joints.
  std::vector<SpatialVector> S;
  /// Motion subspace of 3-DoF joints.
  std::vector<Matrix63> multdof3_S;
  /// Joint transform X_J(q) of each joint (joint frame to child frame).
  std::vector<SpatialTransform> X_J, X_lambda, X_base;
  /// @var X_lambda
  /// Transform from the parent body's frame to each body's frame, X_J X_T.
  /// @var X_base
  /// Transform from base coordinates to each body's frame.

  /// Velocity-product acceleration c = c_J + v x v_J of each body (body coordinates).
  std::vector<SpatialVector> c, pA, U;
  /// @var pA
  /// Articulated-body bias force of each body (Featherstone Table 7.1, body coordinates).
  /// @var U
  /// Articulated-body algorithm, 1-DoF joints: U = IA S.

  /// Articulated-body inertias (body coordinates).
  std::vector<SpatialMatrix> IA;
  /// Articulated-body algorithm, 1-DoF joints: d = S^T U.
  VectorN d, u;
  /// @var u
  /// Articulated-body algorithm, 1-DoF joints: u = tau - S^T pA.

  /// Articulated-body algorithm, 3-DoF joints: U = IA S.
  std::vector<Matrix63> multdof3_U;
  /// Articulated-body algorithm, 3-DoF joints: (S^T U)^-1.
  std::vector<Matrix3> multdof3_Dinv;
  /// Articulated-body algorithm, 3-DoF joints: tau - S^T pA.
  std::vector<Vector3> multdof3_u;

  /// Body forces of the recursive Newton-Euler algorithm (body coordinates).
  std::vector<SpatialVector> f;
  /// Composite rigid-body inertias of the subtrees, body coordinates (RBDL's
  /// member; Sinew's CRBA works in base coordinates, Ic_base, and leaves it).
  std::vector<SpatialRigidBodyInertia> Ic;
  /// CRBA: composite rigid-body inertias of the subtrees in base coordinates.
  std::vector<SpatialRigidBodyInertia> Ic_base;
  /// CRBA: motion subspace of every DoF in base coordinates (6 x qdot_size).
  Eigen::Matrix<T, 6, Eigen::Dynamic> S_base;
  /// Composite momenta (RBDL's member; sized, not used by the algorithms).
  std::vector<SpatialVector> hc, hdotc;
  /// @var hdotc
  /// Rates of the composite momenta (RBDL's member; sized, not used by the algorithms).

  /// Work arrays of InverseDynamicsDerivatives and ForwardDynamicsDerivatives
  /// (rbdl/Derivatives.h), all in base coordinates. resize() leaves them
  /// empty; the first derivative call on this Data sizes the ones it uses (an
  /// O(1) check on later calls), so that a Data costs O(n) memory until then
  /// (H and dtau_dqdot, n x n, only ForwardDynamicsDerivatives sizes). The
  /// formulas are at the top of src/Derivatives.cc.
  struct DerivativeWork {
    std::vector<SpatialVector> v;             ///< per body: spatial velocity
    std::vector<SpatialVector> a;             ///< per body: acceleration, with the gravity offset
    std::vector<SpatialVector> F;             ///< per body: inertial force of the subtree
    std::vector<SpatialVector> F_ext;         ///< per body: external force of the subtree
    std::vector<SpatialRigidBodyInertia> Ic;  ///< per body: inertia of the subtree
    /// Per body: the 3x3 T of M = v x* I - I v x + (. x* I v) = [T 0; -2 p x 0],
    /// summed over the subtree.
    std::vector<Matrix3> Tc;
    std::vector<Vector3> pc;  ///< per body: p (linear part of I v) summed over the subtree
    Eigen::Matrix<T, 6, Eigen::Dynamic> S;        ///< per DoF: motion subspace column
    Eigen::Matrix<T, 6, Eigen::Dynamic> w;        ///< per DoF: S x v_parent
    Eigen::Matrix<T, 6, Eigen::Dynamic> c;        ///< per DoF: w x v_parent - S x a_parent
    Eigen::Matrix<T, 6, Eigen::Dynamic> psi;      ///< per DoF: (v_parent + v) x S
    Eigen::Matrix<T, 6, Eigen::Dynamic> alpha;    ///< per DoF: Mc^T S
    Eigen::Matrix<T, 6, Eigen::Dynamic> beta;     ///< per DoF: Ic S
    Eigen::Matrix<T, 6, Eigen::Dynamic> zeta;     ///< per DoF: S x* F - Mc w + Ic c
    Eigen::Matrix<T, 6, Eigen::Dynamic> gamma;    ///< per DoF: Mc S + Ic psi
    Eigen::Matrix<T, 6, Eigen::Dynamic> epsilon;  ///< per DoF: -S x* F_ext
    /// Joint-space inertia, then L^T of its factorisation H = L^T L, then the
    /// RNEA derivative with respect to q (forward-dynamics derivatives).
    Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> H;
    /// The RNEA derivative with respect to qdot (forward-dynamics derivatives).
    Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> dtau_dqdot;
    /// Per DoF: tau - C(q, qdot), the right-hand side of H qddot.
    Eigen::Matrix<T, Eigen::Dynamic, 1> rhs;
  };
  DerivativeWork derivative_work;  ///< Work arrays of the analytic derivatives.
};

/// The Data of the double algorithms, as used with the thread-safe forms.
typedef DataTpl<double> Data;

/// The multibody model: a tree of bodies connected by joints, with RBDL
/// 3.3's members. It inherits a Data, the state of the RBDL-style functions.
struct RBDL_DLLAPI Model : public DataTpl<double> {
  /// A model with only the mass-less root body 0 ("ROOT"), no degrees of
  /// freedom and gravity (0, -9.81, 0).
  Model();

  /// Parent body of each body (lambda[0] = 0), movable bodies only.
  std::vector<unsigned int> lambda;
  /// Parent of each degree of freedom, 1-based (0 = none), size dof_count + 1:
  /// the expanded parent array of Featherstone section 6.5.
  std::vector<unsigned int> lambda_q;
  /// Children of each body.
  std::vector<std::vector<unsigned int> > mu;
  /// Sinew addition: for each DoF k (0-based), the first DoF of the longest
  /// run first, first + 1, ..., k in which each DoF is the parent of the next
  /// (lambda_q), kept by AddBody. The ancestors of a DoF are a few such runs
  /// (Internal::forEachRunToRoot), walked without following lambda_q entry by entry.
  std::vector<int> dof_chain_start;

  unsigned int dof_count;  ///< Number of degrees of freedom.
  /// Size of q: dof_count plus one w entry per spherical joint.
  unsigned int q_size;
  unsigned int qdot_size;  ///< Size of qdot, qddot and tau (= dof_count).
  /// Id returned by the last AddBody (the parent used by AppendBody).
  unsigned int previously_added_body_id;

  /// Sinew addition: identifies the model's structure (bodies, joints,
  /// sizes). A new Model, and every AddBody, draws a value never used before
  /// (process-wide); a copy keeps it, being structurally identical, so a
  /// Data made for the original also serves the copy (see DataTpl::model_revision).
  std::uint64_t structure_revision;

  /// Gravity (m/s^2, base coordinates); default (0, -9.81, 0).
  Math::Vector3d gravity;

  /// Joint of each movable body, indexed by body id (mJoints[0] is undefined).
  std::vector<Joint> mJoints;
  /// Joint indices grouped by joint type.
  std::vector<unsigned int> mJointUpdateOrder;
  /// Sinew addition: the signed coordinate axis of each body's joint (index -1
  /// for every joint that is not a rotation about +-e_k, and for the root),
  /// classified once by AddBody with Internal::unitRotationAxis(const Joint&)
  /// so the algorithms' fast paths do not re-examine the joint's axes. A joint
  /// edited in mJoints after AddBody keeps the classification of the original.
  std::vector<Internal::CoordinateRotationAxis> joint_rotation_axis;
  /// Fixed transform from the parent body's frame to each joint's frame.
  std::vector<Math::SpatialTransform> X_T;
  unsigned int mFixedJointCount;  ///< Number of fixed bodies.
  /// Index in q of the w component of each spherical joint's quaternion.
  std::vector<unsigned int> multdof3_w_index;
  /// User-owned custom joints (RBDL semantics: the Model does not delete them).
  std::vector<CustomJoint*> mCustomJoints;

  /// Spatial inertia of each body in its own frame.
  std::vector<Math::SpatialRigidBodyInertia> I;

  /// Bodies attached by fixed joints; id = fixed_body_discriminator + index.
  std::vector<FixedBody> mFixedBodies;
  /// Ids of fixed bodies start here.
  unsigned int fixed_body_discriminator;
  /// Movable bodies indexed by id (mBodies[0] is the mass-less root), with
  /// the inertia of their fixed bodies merged in.
  std::vector<Body> mBodies;
  /// Body names (movable and fixed) to ids; "ROOT" is 0.
  std::map<std::string, unsigned int> mBodyNameMap;

  /// Adds `body` to `parent_id` through `joint`, whose frame is `joint_frame`
  /// relative to the parent's frame. Returns the new body's id (a fixed-body
  /// id for JointTypeFixed). Throws RBDLInvalidParameterError on an unknown
  /// parent, a duplicate name, an undefined joint or invalid inertia.
  unsigned int AddBody(const unsigned int parent_id, const Math::SpatialTransform& joint_frame,
                       const Joint& joint, const Body& body, std::string body_name = "");
  /// AddBody for a JointTypeSpherical joint; throws
  /// RBDLInvalidParameterError for any other joint type.
  unsigned int AddBodySphericalJoint(const unsigned int parent_id,
                                     const Math::SpatialTransform& joint_frame, const Joint& joint,
                                     const Body& body, std::string body_name = "");
  /// AddBody to the body added last.
  unsigned int AppendBody(const Math::SpatialTransform& joint_frame, const Joint& joint,
                          const Body& body, std::string body_name = "");
  /// Adds a body with a user-defined joint. The Model keeps the pointer and
  /// does not take ownership.
  unsigned int AddBodyCustomJoint(const unsigned int parent_id,
                                  const Math::SpatialTransform& joint_frame,
                                  CustomJoint* custom_joint, const Body& body,
                                  std::string body_name = "");

  /// Id of a named body, or std::numeric_limits<unsigned int>::max() if unknown.
  unsigned int GetBodyId(const char* body_name) const {
    auto it = mBodyNameMap.find(body_name);
    if (it == mBodyNameMap.end()) return std::numeric_limits<unsigned int>::max();
    return it->second;
  }
  /// Name of a body (movable or fixed), "" if it has none.
  std::string GetBodyName(unsigned int body_id) const;
  /// True if body_id is the id of a fixed body of this model.
  bool IsFixedBodyId(unsigned int body_id) const {
    return body_id >= fixed_body_discriminator &&
           body_id < std::numeric_limits<unsigned int>::max() &&
           body_id - fixed_body_discriminator < mFixedBodies.size();
  }
  /// True for the id of a movable body (not the root 0) or of a fixed body.
  bool IsBodyId(unsigned int id) const {
    if (id > 0 && id < mBodies.size()) return true;
    return IsFixedBodyId(id);
  }
  /// Parent of a body, skipping the virtual bodies of emulated joints.
  unsigned int GetParentBodyId(unsigned int id) const;
  /// Joint frame of a body relative to its (non-virtual) parent.
  Math::SpatialTransform GetJointFrame(unsigned int id) const;
  /// Changes the joint frame of a movable body (not supported for fixed bodies).
  void SetJointFrame(unsigned int id, const Math::SpatialTransform& transform);

  /// Quaternion of spherical joint i read from Q.
  Math::Quaternion GetQuaternion(unsigned int i, const Math::VectorNd& Q) const;
  /// Writes the quaternion of spherical joint i into Q.
  void SetQuaternion(unsigned int i, const Math::Quaternion& quat, Math::VectorNd& Q) const;

  /// Recomputes I[id] (and Ic[id]) from mBodies[id] of a movable body after
  /// mBodies[id] was changed; throws RBDLInvalidParameterError for other ids
  /// or an invalid body.
  void UpdateInertiaMatrixForBody(const unsigned int id);
  /// Sets the mass (kg) of movable body id (the other parameters unchanged).
  void SetBodyMass(const unsigned int id, const double mass);
  /// Sets the rotational inertia about the centre of mass (kg m^2, body axes)
  /// of movable body id.
  void SetBodyInertia(const unsigned int id, const Math::Matrix3d& inertia);
  /// Sets the centre of mass (m, body coordinates) of movable body id.
  void SetBodyCenterOfMass(const unsigned int id, const Math::Vector3d& com);
  /// Sets mass (kg), inertia about the centre of mass (kg m^2) and centre of
  /// mass (m, body coordinates) of movable body id and updates I[id].
  /// Throws RBDLInvalidParameterError for a fixed or unknown id or invalid values.
  void SetBodyInertialParameters(const unsigned int id, const double mass,
                                 const Math::Matrix3d& inertia, const Math::Vector3d& com);

  /// The Model's own state, which the RBDL-style functions use.
  Data& internalData() { return *this; }
  /// The Model's own state (read-only).
  const Data& internalData() const { return *this; }

 private:
  /// Ids of the bodies with a spherical joint, in the order of their w entries in q.
  std::vector<unsigned int> spherical_joint_ids;

  unsigned int AddBodyFixedJoint(const unsigned int parent_id,
                                 const Math::SpatialTransform& joint_frame, const Joint& joint,
                                 const Body& body, std::string body_name);
  unsigned int AddBodyMultiDofJoint(const unsigned int parent_id,
                                    const Math::SpatialTransform& joint_frame, const Joint& joint,
                                    const Body& body, std::string body_name);
  void checkBodyId(unsigned int id, const char* function) const;
};

}  // namespace RigidBodyDynamics

#endif
