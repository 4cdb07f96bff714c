"""Bodies, joints of every type and the Model API."""

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

import sinew

UNKNOWN_ID = np.iinfo(np.uint32).max


def test_body_constructors_and_fields():
    inertia = np.array([[0.3, 0.01, 0.02], [0.01, 0.4, 0.03], [0.02, 0.03, 0.5]])
    body = sinew.Body(2., [0.1, 0.2, 0.3], inertia)
    assert body.mMass == 2.
    assert_array_equal(body.mCenterOfMass, [0.1, 0.2, 0.3])
    assert_array_equal(body.mInertia, inertia)
    assert not body.mIsVirtual
    # RBDL's 3-vector constructor puts the values on the diagonal as they are.
    gyration = sinew.Body(2., [0., 0., 0.], [1., 2., 3.])
    assert_array_equal(gyration.mInertia, np.diag([1., 2., 3.]))
    assert_array_equal(sinew.Body.fromMassComGyration(2., [0., 0., 0.], [1., 2., 3.]).mInertia,
                       np.diag([1., 2., 3.]))
    assert_array_equal(sinew.Body.fromMassComInertia(2., [0.1, 0.2, 0.3], inertia).mInertia, inertia)
    empty = sinew.Body()
    assert empty.mMass == 0.
    # Fields are views and assignable.
    empty.mMass = 1.5
    empty.mCenterOfMass = [1., 0., 0.]
    empty.mCenterOfMass[2] = 4.
    empty.mInertia = np.eye(3)
    empty.mIsVirtual = True
    assert empty.mMass == 1.5 and empty.mIsVirtual
    assert_array_equal(empty.mCenterOfMass, [1., 0., 4.])
    assert "Body(mass=1.5" in repr(empty)


def test_body_join_and_separate():
    a = sinew.Body(1., [0.1, 0., 0.], np.diag([0.1, 0.2, 0.3]))
    b = sinew.Body(2., [0., 0.2, 0.], np.diag([0.2, 0.1, 0.4]))
    X = sinew.Xtrans([0.5, 0., 0.]) * sinew.Xrotz(0.3)
    joined = sinew.Body(a.mMass, a.mCenterOfMass, a.mInertia)
    joined.Join(X, b)
    assert joined.mMass == 3.
    # The centre of mass of b, expressed in a's frame, is X^-1 applied to b's point.
    com_b_in_a = X.r + X.E.T @ b.mCenterOfMass
    assert_allclose(joined.mCenterOfMass, (1. * a.mCenterOfMass + 2. * com_b_in_a) / 3., atol=1e-14)
    joined.Separate(X, b)
    assert_allclose(joined.mMass, a.mMass)
    assert_allclose(joined.mCenterOfMass, a.mCenterOfMass, atol=1e-14)
    assert_allclose(joined.mInertia, a.mInertia, atol=1e-14)
    R = sinew.rotz(0.4)
    assert_allclose(sinew.Body.TransformInertiaToBodyFrame(a.mInertia, R), R @ a.mInertia @ R.T)


def test_fixed_body():
    body = sinew.Body(1.2, [0., 0.1, 0.], np.eye(3) * 0.1)
    fixed = sinew.FixedBody.CreateFromBody(body)
    assert fixed.mMass == 1.2
    assert_array_equal(fixed.mCenterOfMass, body.mCenterOfMass)
    assert_array_equal(fixed.mInertia, body.mInertia)
    assert_array_equal(fixed.ToBody().mInertia, body.mInertia)
    other = sinew.FixedBody()
    other.mMass = 2.
    other.mCenterOfMass = [1., 2., 3.]
    other.mInertia = np.eye(3)
    other.mMovableParent = 3
    other.mParentTransform = sinew.Xtrans([0., 0., 1.])
    other.mBaseTransform = sinew.Xrotx(0.1)
    assert other.mMovableParent == 3
    assert_array_equal(other.mParentTransform.r, [0., 0., 1.])
    assert_allclose(other.mBaseTransform.E, sinew.rotx(0.1))
    assert other.ToBody().mMass == 2.


# Every joint type with (q_size, qdot_size) increments it adds to a model.
JOINTS = [
    (lambda: sinew.Joint(sinew.JointTypeRevoluteX), 1, 1),
    (lambda: sinew.Joint(sinew.JointTypeRevoluteY), 1, 1),
    (lambda: sinew.Joint(sinew.JointTypeRevoluteZ), 1, 1),
    (lambda: sinew.Joint(sinew.JointTypeRevolute, [0.6, 0., 0.8]), 1, 1),
    (lambda: sinew.Joint(sinew.JointTypePrismatic, [0., 1., 0.]), 1, 1),
    (lambda: sinew.Joint([0., 0., 1., 0.1, 0., 0.]), 1, 1),  # helical
    (lambda: sinew.Joint(sinew.JointTypeSpherical), 4, 3),
    (lambda: sinew.Joint(sinew.JointTypeEulerZYX), 3, 3),
    (lambda: sinew.Joint(sinew.JointTypeEulerXYZ), 3, 3),
    (lambda: sinew.Joint(sinew.JointTypeEulerYXZ), 3, 3),
    (lambda: sinew.Joint(sinew.JointTypeEulerZXY), 3, 3),
    (lambda: sinew.Joint(sinew.JointTypeTranslationXYZ), 3, 3),
    (lambda: sinew.Joint.fromJointType(sinew.JointTypeFloatingBase), 7, 6),
    (lambda: sinew.Joint(sinew.JointTypeFixed), 0, 0),
    (lambda: sinew.Joint([1., 0., 0., 0., 0., 0.], [0., 0., 0., 0., 1., 0.]), 2, 2),
    (lambda: sinew.Joint(*np.eye(6)[:3]), 3, 3),
    (lambda: sinew.Joint(*np.eye(6)[:4]), 4, 4),
    (lambda: sinew.Joint(*np.eye(6)[:5]), 5, 5),
    (lambda: sinew.Joint.fromJointAxes(np.eye(6)), 6, 6),
]


def test_joint_types_and_axes():
    assert sinew.Joint().mJointType == sinew.JointTypeUndefined
    revolute = sinew.Joint(sinew.JointTypeRevolute, [0.6, 0., 0.8])
    assert revolute.mJointType == sinew.JointTypeRevolute
    assert_allclose(revolute.getJointAxis(0), [0.6, 0., 0.8, 0., 0., 0.])
    assert revolute.mDoFCount == 1
    helical = sinew.Joint([0., 0., 1., 0.1, 0., 0.])
    assert helical.mJointType == sinew.JointTypeHelical
    assert sinew.Joint([0., 0., 0., 1., 0., 0.]).mJointType == sinew.JointTypePrismatic
    assert sinew.Joint([0., 1., 0., 0., 0., 0.]).mJointType == sinew.JointTypeRevoluteY
    assert sinew.Joint(*np.eye(6)[:2]).mJointType == sinew.JointType2DoF
    six = sinew.Joint.fromJointAxes(np.eye(6))
    assert six.mJointType == sinew.JointType6DoF
    assert_array_equal(six.mJointAxes, np.eye(6))
    assert sinew.Joint(sinew.JointTypeCustom, 2).mDoFCount == 2
    spherical = sinew.Joint(sinew.JointTypeSpherical)
    assert spherical.mJointAxes.shape == (3, 6)
    assert spherical.q_index == 0 and spherical.custom_joint_index == -1
    assert spherical.validate_spatial_axis([1., 0., 0., 0., 0., 0.])
    assert not helical.validate_spatial_axis([0., 0., 1., 0.1, 0., 0.])
    with pytest.raises(sinew.RBDLInvalidParameterError, match="does not exist"):
        revolute.getJointAxis(1)
    with pytest.raises(sinew.RBDLInvalidParameterError, match="needs an axis"):
        sinew.Joint(sinew.JointTypeRevolute)
    with pytest.raises(sinew.RBDLInvalidParameterError, match="expected 1 to 6 spatial axes"):
        sinew.Joint(*np.eye(6), np.eye(6)[0])
    assert "Joint(Spherical, dofs=3)" == repr(spherical)
    assert sinew.JointMap[sinew.JointTypeRevoluteX.value][0] == "RevoluteX"
    assert sinew.AxisMap == ["Rx", "Ry", "Rz", "Tx", "Ty", "Tz"]


def build_chain_of_every_joint():
    model = sinew.Model()
    body = sinew.Body(1., [0.1, 0.05, -0.02], np.diag([0.02, 0.03, 0.04]))
    q_size = qdot_size = 0
    ids = []
    for k, (make, dq, dqdot) in enumerate(JOINTS):
        ids.append(model.AppendBody(sinew.Xtrans([0.1, 0., 0.05]), make(), body, "b%d" % k))
        q_size += dq
        qdot_size += dqdot
        assert (model.q_size, model.qdot_size) == (q_size, qdot_size), JOINTS[k]
    return model, ids


def test_model_with_every_joint_type():
    model, ids = build_chain_of_every_joint()
    assert model.dof_count == model.qdot_size
    # Spherical and floating-base joints keep their quaternion's w at the end of q.
    assert model.q_size == model.qdot_size + 2
    assert len(model.mBodies) == len(model.mJoints)
    fixed_id = ids[13]
    assert model.IsFixedBodyId(fixed_id) and model.IsBodyId(fixed_id)
    assert fixed_id >= model.fixed_body_discriminator
    assert model.mFixedJointCount >= 1
    assert len(model.mFixedBodies) == 1
    assert model.GetBodyName(fixed_id) == "b13"
    assert model.GetBodyId("b13") == fixed_id
    assert model.GetBodyId("no such body") == UNKNOWN_ID
    assert not model.IsBodyId(UNKNOWN_ID)
    # Emulated joints add mass-less virtual bodies.
    assert any(b.mIsVirtual for b in model.mBodies)
    assert model.GetParentBodyId(ids[1]) == ids[0]
    assert model.previously_added_body_id == ids[-1]
    assert sorted(model.mJointUpdateOrder) == list(range(len(model.mJoints)))
    assert len(model.X_T) == len(model.mJoints)
    assert model.lambda_[ids[1]] == ids[0]
    assert len(model.lambda_q) == model.dof_count + 1
    assert ids[1] in model.mu[ids[0]]
    assert model.mBodyNameMap["b0"] == ids[0]
    assert len(model.multdof3_w_index) == len(model.mJoints)
    assert isinstance(model.I[ids[0]], sinew.SpatialRigidBodyInertia)
    assert_allclose(model.mJoints[ids[0]].getJointAxis(0), [1., 0., 0., 0., 0., 0.])
    assert "q_size=%d" % model.q_size in repr(model)


def test_model_edits_and_lookups():
    model = sinew.Model()
    assert_array_equal(model.gravity, [0., -9.81, 0.])
    model.gravity = [0., 0., -9.81]
    model.gravity[0] = 0.5
    assert_array_equal(model.gravity, [0.5, 0., -9.81])
    body = sinew.Body(1., [0., 0., 0.5], np.eye(3) * 0.1)
    a = model.AddBody(0, sinew.Xtrans([0., 0., 1.]), sinew.Joint(sinew.JointTypeRevoluteY), body, "a")
    b = model.AddBodySphericalJoint(a, sinew.Xtrans([0., 0., 1.]), sinew.Joint(sinew.JointTypeSpherical),
                                    body, "b")
    assert model.GetParentBodyId(b) == a
    assert_array_equal(model.GetJointFrame(b).r, [0., 0., 1.])
    model.SetJointFrame(b, sinew.Xtrans([0., 0.2, 1.]))
    assert_array_equal(model.GetJointFrame(b).r, [0., 0.2, 1.])
    model.SetBodyMass(b, 3.)
    model.SetBodyCenterOfMass(b, [0.1, 0., 0.])
    model.SetBodyInertia(b, np.eye(3) * 0.3)
    assert model.mBodies[b].mMass == 3.
    assert_array_equal(model.mBodies[b].mCenterOfMass, [0.1, 0., 0.])
    model.SetBodyInertialParameters(a, 2., np.eye(3) * 0.2, [0., 0., 0.4])
    assert model.I[a].m == 2.
    # The list attributes are copies: editing one leaves the model as it was.
    copy = model.mBodies[a]
    copy.mMass = 10.
    model.UpdateInertiaMatrixForBody(a)
    assert model.I[a].m == 2. and model.mBodies[a].mMass == 2.
    # Holding an element while the model grows is safe.
    held = model.mBodies[b]
    for k in range(20):
        model.AppendBody(sinew.SpatialTransform(), sinew.Joint(sinew.JointTypeRevoluteX), body, "x%d" % k)
    assert held.mMass == 3.
    q = np.zeros(model.q_size)
    quat = sinew.Quaternion.fromAxisAngle([0., 0., 1.], 0.5)
    model.SetQuaternion(b, quat, q)
    assert_allclose(model.GetQuaternion(b, q).toNumpy(), quat.toNumpy())
    model.SetQuaternion(b, [0., 0., 0., 1.], q)
    assert_array_equal(model.GetQuaternion(b, q).toNumpy(), [0., 0., 0., 1.])
    with pytest.raises(sinew.RBDLInvalidParameterError, match="has no spherical joint"):
        model.GetQuaternion(a, q)
    with pytest.raises(sinew.RBDLInvalidParameterError):
        model.AddBody(99, sinew.SpatialTransform(), sinew.Joint(sinew.JointTypeRevoluteX), body, "c")
    with pytest.raises(sinew.RBDLInvalidParameterError):
        model.AddBody(0, sinew.SpatialTransform(), sinew.Joint(sinew.JointTypeRevoluteX), body, "a")


def test_model_state_after_kinematics_and_dynamics():
    model, _ = build_chain_of_every_joint()
    rng = np.random.default_rng(3)
    q = rng.uniform(-0.5, 0.5, model.q_size)
    for joint_id, joint in enumerate(model.mJoints):
        if joint.mJointType == sinew.JointTypeSpherical:
            model.SetQuaternion(joint_id, sinew.Quaternion.fromAxisAngle([1., 1., 0.], 0.3), q)
    qdot, tau = rng.standard_normal(model.qdot_size), rng.standard_normal(model.qdot_size)
    qddot = sinew.forward_dynamics(model, q, qdot, tau)
    sinew.UpdateKinematics(model, q, qdot, qddot)
    n = len(model.mBodies)
    for name in ("v", "a", "v_J", "c_J", "S", "c", "pA", "U", "f", "hc", "hdotc"):
        assert getattr(model, name).shape == (n, 6), name
    assert model.multdof3_u.shape == (n, 3)
    assert model.IA.shape == (n, 6, 6)
    assert model.multdof3_S.shape == (n, 6, 3)
    assert model.multdof3_U.shape == (n, 6, 3)
    assert model.multdof3_Dinv.shape == (n, 3, 3)
    assert model.d.shape == (n,) and model.u.shape == (n,)
    assert len(model.X_J) == len(model.X_lambda) == len(model.X_base) == n
    sinew.CompositeRigidBodyAlgorithm(model, q, np.zeros((model.qdot_size, model.qdot_size)))
    assert len(model.Ic) == n
    # X_base of body 1 is its joint transform after the fixed joint frame.
    assert_allclose(model.X_base[1].toMatrix(), (model.X_J[1] * model.X_T[1]).toMatrix(), atol=1e-14)
    assert_allclose(model.X_lambda[1].toMatrix(), model.X_base[1].toMatrix(), atol=1e-14)
    # Velocity of body 1 = S qdot of its revolute-x joint.
    assert_allclose(model.v[1], model.S[1] * qdot[0], atol=1e-14)


def test_joint_calculations():
    model = sinew.Model()
    body = sinew.Body(1., [0., 0., 0.], np.eye(3))
    a = model.AppendBody(sinew.Xtrans([0., 0., 1.]), sinew.Joint(sinew.JointTypeRevoluteZ), body)
    s = model.AppendBody(sinew.SpatialTransform(), sinew.Joint(sinew.JointTypeEulerZYX), body)
    q, qdot = np.array([0.3, 0.1, 0.2, 0.3]), np.array([0.5, 0.1, 0.2, 0.3])
    assert_allclose(sinew.jcalc_XJ(model, a, q).E, sinew.rotz(0.3), atol=1e-15)
    sinew.jcalc(model, a, q, qdot)
    assert_allclose(model.v_J[a], [0., 0., 0.5, 0., 0., 0.])
    assert_allclose(model.X_lambda[a].r, [0., 0., 1.])
    sinew.jcalc_X_lambda_S(model, s, q)
    assert_allclose(model.X_J[s].E, sinew.rotx(0.3) @ sinew.roty(0.2) @ sinew.rotz(0.1), atol=1e-15)
    with pytest.raises(sinew.RBDLInvalidParameterError, match="only for one-DoF joints"):
        sinew.jcalc_XJ(model, s, q)
    for call in (lambda: sinew.jcalc(model, 5, q, qdot), lambda: sinew.jcalc_XJ(model, 0, q),
                 lambda: sinew.jcalc_X_lambda_S(model, 3, q)):
        with pytest.raises(sinew.RBDLInvalidParameterError, match="does not exist"):
            call()
    with pytest.raises(sinew.RBDLSizeMismatchError, match=r"expected \(4,\)"):
        sinew.jcalc(model, a, q[:2], qdot)
    with pytest.raises(sinew.RBDLSizeMismatchError, match=r"expected \(4,\)"):
        sinew.jcalc(model, a, q, qdot[:3])
    with pytest.raises(sinew.RBDLSizeMismatchError):
        sinew.jcalc_XJ(model, a, q[:1])
    with pytest.raises(sinew.RBDLSizeMismatchError):
        sinew.jcalc_X_lambda_S(model, a, q[:1])


class CustomRevoluteZ(sinew.CustomJoint):
    """A revolute joint about z written in Python."""

    def __init__(self):
        sinew.CustomJoint.__init__(self, 1)
        self.S = [[0.], [0.], [1.], [0.], [0.], [0.]]
        self.calls = 0

    def jcalc(self, model, joint_id, q, qdot):
        self.calls += 1
        i = model.mJoints[joint_id].q_index
        return sinew.Xrotz(q[i]), self.S[:, 0] * qdot[i], np.zeros(6)

    def jcalc_X_lambda_S(self, model, joint_id, q):
        return sinew.Xrotz(q[model.mJoints[joint_id].q_index])


def test_custom_joint_written_in_python_equals_the_built_in_joint():
    rng = np.random.default_rng(11)
    body_1 = sinew.Body(1.3, [0.2, 0.1, 0.], np.diag([0.02, 0.03, 0.04]))
    body_2 = sinew.Body(0.7, [0.1, -0.1, 0.2], np.diag([0.01, 0.02, 0.02]))
    frame_1 = sinew.Xtrans([0.1, 0.2, 0.3]) * sinew.Xrotx(0.4)
    frame_2 = sinew.Xtrans([0.5, 0., 0.]) * sinew.Xroty(-0.3)
    custom = CustomRevoluteZ()
    assert custom.mDoFCount == 1 and custom.S.shape == (6, 1)
    with_custom, native = sinew.Model(), sinew.Model()
    c1 = with_custom.AddBodyCustomJoint(0, frame_1, custom, body_1, "c")
    with_custom.AddBody(c1, frame_2, sinew.Joint(sinew.JointTypeEulerZYX), body_2, "d")
    n1 = native.AddBody(0, frame_1, sinew.Joint(sinew.JointTypeRevoluteZ), body_1, "c")
    native.AddBody(n1, frame_2, sinew.Joint(sinew.JointTypeEulerZYX), body_2, "d")
    assert with_custom.mJoints[c1].mJointType == sinew.JointTypeCustom
    assert with_custom.mJoints[c1].custom_joint_index == 0
    del custom  # the model keeps its custom joint alive
    q, qdot, qddot = rng.standard_normal(4), rng.standard_normal(4), rng.standard_normal(4)
    assert_allclose(sinew.inverse_dynamics(with_custom, q, qdot, qddot),
                    sinew.inverse_dynamics(native, q, qdot, qddot), atol=1e-12)
    tau = sinew.inverse_dynamics(native, q, qdot, qddot)
    assert_allclose(sinew.forward_dynamics(with_custom, q, qdot, tau), qddot, atol=1e-10)
    assert_allclose(sinew.composite_rigid_body_algorithm(with_custom, q),
                    sinew.composite_rigid_body_algorithm(native, q), atol=1e-12)
    assert_allclose(sinew.calc_point_jacobian(with_custom, q, 2, [0.1, 0.2, 0.3]),
                    sinew.calc_point_jacobian(native, q, 2, [0.1, 0.2, 0.3]), atol=1e-12)
    assert with_custom.mJoints[c1].custom_joint_index == 0


class Incomplete(sinew.CustomJoint):
    def __init__(self):
        super().__init__(1)
        self.S = np.eye(6)[:, 2:3]


def test_custom_joint_errors():
    model = sinew.Model()
    joint = Incomplete()
    model.AddBodyCustomJoint(0, sinew.SpatialTransform(), joint, sinew.Body(1., [0., 0., 0.], np.eye(3)))
    with pytest.raises(sinew.RBDLMissingImplementationError, match="CustomJoint.jcalc is not implemented"):
        sinew.forward_dynamics(model, np.zeros(1), np.zeros(1), np.zeros(1))
    with pytest.raises(sinew.RBDLSizeMismatchError, match=r"expected \(6, 1\)"):
        joint.S = np.zeros((6, 2))
    with pytest.raises(sinew.RBDLInvalidParameterError, match="mDoFCount"):
        sinew.Model().AddBodyCustomJoint(0, sinew.SpatialTransform(), sinew.CustomJoint(0),
                                         sinew.Body(1., [0., 0., 0.], np.eye(3)))
