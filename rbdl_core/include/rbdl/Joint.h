/// @file
/// Joints (RBDL 3.3 Joint.h). A joint's motion subspace S holds one spatial
/// axis [angular; linear] per degree of freedom, in child coordinates.
#ifndef RBDL_JOINT_H
#define RBDL_JOINT_H

#include <array>

#include "rbdl/rbdl_math.h"
#include "rbdl/rbdl_errors.h"

namespace RigidBodyDynamics {

struct Model;
template <typename T>
struct DataTpl;

/// The joint types of RBDL 3.3, in RBDL's order.
enum JointType {
  JointTypeUndefined = 0,
  JointTypeRevolute,
  JointTypePrismatic,
  JointTypeRevoluteX,
  JointTypeRevoluteY,
  JointTypeRevoluteZ,
  JointTypeSpherical,  ///< quaternion (x, y, z at q_index, w at the end of q); qdot = omega in body
                       ///< frame
  JointTypeEulerZYX,   ///< E = rotx(q2) roty(q1) rotz(q0)
  JointTypeEulerXYZ,   ///< E = rotz(q2) roty(q1) rotx(q0)
  JointTypeEulerYXZ,   ///< E = rotz(q2) rotx(q1) roty(q0)
  JointTypeEulerZXY,   ///< E = roty(q2) rotx(q1) rotz(q0)
  JointTypeTranslationXYZ,
  JointTypeFloatingBase,  ///< added as TranslationXYZ + Spherical
  JointTypeFixed,         ///< merged into the movable parent
  JointTypeHelical,       ///< one axis with angular and linear part
  JointType1DoF,
  JointType2DoF,  ///< emulated by a chain of mass-less virtual bodies
  JointType3DoF,
  JointType4DoF,
  JointType5DoF,
  JointType6DoF,
  JointTypeCustom,
};

/// Name and abbreviation of each JointType, indexed by the enum.
struct JointTypeName {
  const char* name;  ///< For example "RevoluteX".
  const char* abbr;  ///< For example "REVOLUTE_X".
};
/// Name and abbreviation of every JointType, indexed by the enum value.
extern RBDL_DLLAPI const JointTypeName JointMap[JointTypeCustom + 1];
/// Names of the six unit spatial axes: Rx, Ry, Rz, Tx, Ty, Tz.
extern RBDL_DLLAPI const char* const AxisMap[6];

/// A joint: its type, its spatial axes [angular; linear] (child coordinates)
/// and, once added to a Model, the index of its first coordinate in q.
struct RBDL_DLLAPI Joint {
  /// JointTypeUndefined (AddBody refuses it).
  Joint();
  /// A joint of the given type with its canonical axes. Throws
  /// RBDLInvalidParameterError for types that need axes (Revolute,
  /// Prismatic, Custom, 1DoF to 6DoF) — use the other constructors for them.
  Joint(JointType type);
  /// JointTypeCustom with the given number of degrees of freedom (1 to 6).
  Joint(JointType type, int degreesOfFreedom);
  /// JointTypeRevolute or JointTypePrismatic about / along the unit vector
  /// `joint_axis` (child coordinates).
  Joint(const JointType joint_type, const Math::Vector3d& joint_axis);
  /// One spatial axis: RevoluteX/Y/Z for the unit rotation axes, Prismatic
  /// when the angular part is zero, Helical otherwise (as RBDL).
  Joint(const Math::SpatialVector& axis_0);
  /// Emulated 2-DoF joint (JointType2DoF): one single-axis joint per axis, in
  /// this order, joined by mass-less virtual bodies when added to a Model.
  Joint(const Math::SpatialVector& axis_0, const Math::SpatialVector& axis_1);
  /// Emulated 3-DoF joint (JointType3DoF), axes in coordinate order.
  Joint(const Math::SpatialVector& axis_0, const Math::SpatialVector& axis_1,
        const Math::SpatialVector& axis_2);
  /// Emulated 4-DoF joint (JointType4DoF), axes in coordinate order.
  Joint(const Math::SpatialVector& axis_0, const Math::SpatialVector& axis_1,
        const Math::SpatialVector& axis_2, const Math::SpatialVector& axis_3);
  /// Emulated 5-DoF joint (JointType5DoF), axes in coordinate order.
  Joint(const Math::SpatialVector& axis_0, const Math::SpatialVector& axis_1,
        const Math::SpatialVector& axis_2, const Math::SpatialVector& axis_3,
        const Math::SpatialVector& axis_4);
  /// Emulated 6-DoF joint (JointType6DoF), axes in coordinate order.
  Joint(const Math::SpatialVector& axis_0, const Math::SpatialVector& axis_1,
        const Math::SpatialVector& axis_2, const Math::SpatialVector& axis_3,
        const Math::SpatialVector& axis_4, const Math::SpatialVector& axis_5);

  /// Checks that an axis is purely rotational or purely translational (for
  /// Helical joints both parts are allowed by the constructors); returns
  /// true when exactly one of the two parts is non-zero. Throws
  /// RBDLInvalidParameterError for a zero axis, a non-unit rotation part, or
  /// a non-unit translation part of a pure translation.
  bool validate_spatial_axis(Math::SpatialVector& axis);

  /// Spatial axes of the joint, one per degree of freedom.
  std::array<Math::SpatialVector, 6> mJointAxes;
  JointType mJointType;    ///< The joint type.
  unsigned int mDoFCount;  ///< Degrees of freedom (entries in qdot).
  /// Index of the joint's first coordinate in q and qdot.
  unsigned int q_index;
  /// Index into Model::mCustomJoints for custom joints, -1 otherwise.
  int custom_joint_index;

 private:
  void setAxes(std::initializer_list<Math::SpatialVector> axes);
};

namespace Internal {

/// The axis after `axis` in the cyclic order x, y, z (no division, unlike % 3).
inline int nextAxis(int axis) {
  return axis == 2 ? 0 : axis + 1;
}

/// A rotation about a signed coordinate axis, S = sign e_index (child
/// coordinates); index -1 when the joint is not such a rotation.
struct CoordinateRotationAxis {
  int index;    ///< 0 = x, 1 = y, 2 = z; -1 for every other joint.
  double sign;  ///< +1 or -1.
  explicit operator bool() const { return index >= 0; }
};

/// The signed coordinate axis of RevoluteX/Y/Z joints and of the one-DoF
/// Revolute and Helical (zero pitch) joints about +-e_k: URDF's axis
/// "-1 0 0" (six of ANYmal C's twelve joints) becomes a zero-pitch Helical joint, as in
/// RBDL, and takes the same fast paths as RevoluteX with the sign applied.
inline CoordinateRotationAxis unitRotationAxis(const Joint& joint) {
  switch (joint.mJointType) {
    case JointTypeRevoluteX:
      return {0, 1.};
    case JointTypeRevoluteY:
      return {1, 1.};
    case JointTypeRevoluteZ:
      return {2, 1.};
    case JointTypeRevolute:
    case JointTypeHelical: {
      const Math::SpatialVector& axis = joint.mJointAxes[0];
      if (axis[3] != 0. || axis[4] != 0. || axis[5] != 0.) return {-1, 1.};
      for (int k = 0; k < 3; ++k) {
        const int b = nextAxis(k), d = nextAxis(b);
        if ((axis[k] == 1. || axis[k] == -1.) && axis[b] == 0. && axis[d] == 0.)
          return {k, axis[k]};
      }
      return {-1, 1.};
    }
    default:
      return {-1, 1.};
  }
}

}  // namespace Internal

/// RBDL-style joint calculation on the Model's own state: fills
/// X_J, X_lambda, S (or multdof3_S), v_J and c_J of joint joint_id.
RBDL_DLLAPI void jcalc(Model& model, unsigned int joint_id, const Math::VectorNd& q,
                       const Math::VectorNd& qdot);
/// Joint transform X_J of a one-DoF joint (Revolute*, Prismatic, Helical).
RBDL_DLLAPI Math::SpatialTransform jcalc_XJ(Model& model, unsigned int joint_id,
                                            const Math::VectorNd& q);
/// Position-level part of jcalc: X_lambda and S only.
RBDL_DLLAPI void jcalc_X_lambda_S(Model& model, unsigned int joint_id, const Math::VectorNd& q);

/// Joint calculation on a Data (thread-safe form): X_J, X_lambda, S, v_J, c_J.
template <typename T>
void jcalc(const Model& model, DataTpl<T>& data, unsigned int joint_id,
           const Math::VectorNTpl<T>& q, const Math::VectorNTpl<T>& qdot);
/// Position-level joint calculation on a Data: X_J, X_lambda and S.
template <typename T>
void jcalc_X_lambda_S(const Model& model, DataTpl<T>& data, unsigned int joint_id,
                      const Math::VectorNTpl<T>& q);

/// @cond SINEW_INSTANTIATIONS
// The double instances are compiled into the library.
extern template void jcalc<double>(const Model&, DataTpl<double>&, unsigned int,
                                   const Math::VectorNd&, const Math::VectorNd&);
extern template void jcalc_X_lambda_S<double>(const Model&, DataTpl<double>&, unsigned int,
                                              const Math::VectorNd&);
/// @endcond

/// A user-defined joint (RBDL's contract), added with Model::AddBodyCustomJoint.
/// jcalc must set model.X_lambda[joint_id] (= X_J X_T, as RBDL 3.3's custom
/// joints do) or, as older RBDL versions' joints do, model.X_J[joint_id]
/// alone (the library then sets X_lambda = X_J X_T); and
/// model.v_J[joint_id], model.c_J[joint_id] and this->S. jcalc_X_lambda_S
/// must set model.X_lambda[joint_id] and this->S. The constructor sets
/// mDoFCount, S (6 x mDoFCount) and d_u. Custom joints write into the Model,
/// so they work with the RBDL-style functions (the Model's own state) and
/// not with separate Data objects.
struct RBDL_DLLAPI CustomJoint {
  /// A joint without degrees of freedom; the derived constructor sets them.
  CustomJoint() : mDoFCount(0) {}
  virtual ~CustomJoint() {}
  /// Sets model.X_lambda[joint_id] (or model.X_J[joint_id] only),
  /// model.v_J[joint_id], model.c_J[joint_id] and S for the joint's entries
  /// of q and qdot.
  virtual void jcalc(Model& model, unsigned int joint_id, const Math::VectorNd& q,
                     const Math::VectorNd& qdot) = 0;
  /// Sets model.X_lambda[joint_id] (= X_J X_T) and S for q.
  virtual void jcalc_X_lambda_S(Model& model, unsigned int joint_id, const Math::VectorNd& q) = 0;

  unsigned int mDoFCount;     ///< Degrees of freedom (1 to 6).
  Math::SpatialTransform XJ;  ///< For the joint's own use (RBDL's member; not read by the library).
  Math::MatrixNd S;           ///< Motion subspace, 6 x mDoFCount (child coordinates).
  Math::MatrixNd U;           ///< Articulated-body workspace IA S (written by ForwardDynamics).
  Math::MatrixNd Dinv;        ///< Articulated-body workspace (S^T U)^-1.
  Math::VectorNd u;           ///< Articulated-body workspace tau - S^T pA.
  Math::VectorNd d_u;         ///< For the joint's own use (RBDL's member; not read by the library).
};

}  // namespace RigidBodyDynamics

#endif
