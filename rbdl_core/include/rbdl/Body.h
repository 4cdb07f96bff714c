/// @file
/// Rigid bodies and fixed bodies (RBDL 3.3 Body.h).
#ifndef RBDL_BODY_H
#define RBDL_BODY_H

#include "rbdl/rbdl_math.h"

namespace RigidBodyDynamics {

/// A rigid body: mass (kg), centre of mass (m, body frame) and rotational
/// inertia about the centre of mass (kg m^2, body-frame axes).
struct RBDL_DLLAPI Body {
  /// A mass-less body (zero mass, centre of mass and inertia).
  Body()
      : mMass(0.), mCenterOfMass(0., 0., 0.), mInertia(Math::Matrix3d::Zero()), mIsVirtual(false) {}

  /// RBDL's convention: the three values are put on the diagonal of the
  /// inertia about the centre of mass as they are (no squaring, no mass).
  /// @param mass kg
  /// @param com centre of mass (m, body coordinates)
  /// @param gyration_radii diagonal of the inertia about the centre of mass (kg m^2)
  Body(const double& mass, const Math::Vector3d& com, const Math::Vector3d& gyration_radii)
      : mMass(mass), mCenterOfMass(com), mIsVirtual(false) {
    mInertia = Math::Matrix3d(gyration_radii[0], 0., 0., 0., gyration_radii[1], 0., 0., 0.,
                              gyration_radii[2]);
  }

  /// A body with a full inertia tensor.
  /// @param mass kg
  /// @param com centre of mass (m, body coordinates)
  /// @param inertia_C rotational inertia about the centre of mass (kg m^2, body axes)
  Body(const double& mass, const Math::Vector3d& com, const Math::Matrix3d& inertia_C)
      : mMass(mass), mCenterOfMass(com), mInertia(inertia_C), mIsVirtual(false) {}

  /// Rotates an inertia about the centre of mass from a frame rotated by
  /// `rotation` (that frame's axes expressed in body coordinates) into the
  /// body frame: R I R^T.
  static Math::Matrix3d TransformInertiaToBodyFrame(const Math::Matrix3d& inertia,
                                                    const Math::Matrix3d& rotation) {
    return rotation * inertia * rotation.transpose();
  }

  /// Merges other_body into this one (mass, centre of mass and inertia of the
  /// rigid union). `transform` is the transform from this body's frame to the
  /// frame of other_body. Throws RBDLInvalidParameterError if the result would
  /// have zero mass.
  void Join(const Math::SpatialTransform& transform, const Body& other_body);

  /// Removes other_body (previously joined with the same transform). Throws
  /// RBDLInvalidParameterError if no positive mass would remain.
  void Separate(const Math::SpatialTransform& transform, const Body& other_body);

  double mMass;                  ///< Mass (kg).
  Math::Vector3d mCenterOfMass;  ///< Centre of mass (m, body coordinates).
  Math::Matrix3d mInertia;       ///< Rotational inertia about the centre of mass (kg m^2).
  /// True for the mass-less bodies that emulate multi-DoF joints.
  bool mIsVirtual;
};

/// A body attached by a fixed joint; its inertia is merged into mMovableParent.
struct RBDL_DLLAPI FixedBody {
  double mMass = 0.;                                      ///< Mass (kg).
  Math::Vector3d mCenterOfMass = Math::Vector3d::Zero();  ///< Centre of mass (m, own frame).
  Math::Matrix3d mInertia = Math::Matrix3d::Zero();  ///< Inertia about the centre of mass (kg m^2).
  /// Id of the movable body this body is rigidly attached to.
  unsigned int mMovableParent = 0;
  /// Transform from the movable parent's frame to this body's frame.
  Math::SpatialTransform mParentTransform;
  /// Transform from base to this body (updated by the kinematics functions of
  /// the Model's own state).
  Math::SpatialTransform mBaseTransform;

  /// A fixed body with the mass, centre of mass and inertia of body (the
  /// parent and the transforms are set by Model::AddBody).
  static FixedBody CreateFromBody(const Body& body) {
    FixedBody fbody;
    fbody.mMass = body.mMass;
    fbody.mCenterOfMass = body.mCenterOfMass;
    fbody.mInertia = body.mInertia;
    return fbody;
  }
  /// A Body with this body's mass, centre of mass and inertia.
  Body ToBody() const { return Body(mMass, mCenterOfMass, mInertia); }
};

}  // namespace RigidBodyDynamics

#endif
