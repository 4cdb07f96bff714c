"""Spatial algebra, quaternions and math utilities against their definitions in numpy."""

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

import sinew

RNG = np.random.default_rng(20240611)


def skew(v):
    return np.array([[0., -v[2], v[1]], [v[2], 0., -v[0]], [-v[1], v[0], 0.]])


def random_rotation():
    q, r = np.linalg.qr(RNG.standard_normal((3, 3)))
    q = q @ np.diag(np.sign(np.diag(r)))
    if np.linalg.det(q) < 0:
        q[:, 0] *= -1.
    return q


def random_transform():
    return sinew.SpatialTransform(random_rotation(), RNG.standard_normal(3))


def test_spatial_transform_round_trip_and_views():
    E, r = random_rotation(), RNG.standard_normal(3)
    X = sinew.SpatialTransform(E, r)
    assert_array_equal(X.E, E)
    assert_array_equal(X.r, r)
    # E and r are views: writing into them changes the transform.
    X.r[1] = 7.5
    assert X.r[1] == 7.5
    X.E[0, 0] = 2.
    assert X.E[0, 0] == 2.
    X.E = E
    X.r = (1., 2., 3.)
    assert_array_equal(X.E, E)
    assert_array_equal(X.r, [1., 2., 3.])
    assert_array_equal(sinew.SpatialTransform().E, np.eye(3))
    assert_array_equal(sinew.SpatialTransform().r, np.zeros(3))
    assert "SpatialTransform(E=" in repr(X)


def test_spatial_transform_matrices():
    X = random_transform()
    E, r = X.E.copy(), X.r.copy()
    M = np.block([[E, np.zeros((3, 3))], [-E @ skew(r), E]])
    assert_allclose(X.toMatrix(), M, atol=1e-14)
    assert_allclose(X.toMatrixAdjoint(), np.block([[E, -E @ skew(r)], [np.zeros((3, 3)), E]]),
                    atol=1e-14)
    assert_allclose(X.toMatrixTranspose(), M.T, atol=1e-14)
    v, f = RNG.standard_normal(6), RNG.standard_normal(6)
    assert_allclose(X.apply(v), M @ v, atol=1e-13)
    assert_allclose(X.applyTranspose(f), M.T @ f, atol=1e-13)
    assert_allclose(X.applyAdjoint(f), X.toMatrixAdjoint() @ f, atol=1e-13)
    assert_allclose(X.inverse().toMatrix(), np.linalg.inv(M), atol=1e-12)
    Y = random_transform()
    assert_allclose((X * Y).toMatrix(), M @ Y.toMatrix(), atol=1e-12)


def test_spatial_rigid_body_inertia():
    mass, com = 2.5, RNG.standard_normal(3)
    A = RNG.standard_normal((3, 3))
    inertia_c = A @ A.T + np.eye(3)
    I = sinew.SpatialRigidBodyInertia.createFromMassComInertiaC(mass, com, inertia_c)
    assert I.m == mass
    assert_allclose(I.h, mass * com)
    I_origin = inertia_c + mass * skew(com) @ skew(com).T
    assert_allclose(I.inertia(), I_origin, atol=1e-13)
    M = np.block([[I_origin, skew(mass * com)], [skew(mass * com).T, mass * np.eye(3)]])
    assert_allclose(I.toMatrix(), M, atol=1e-13)
    v = RNG.standard_normal(6)
    assert_allclose(I * v, M @ v, atol=1e-12)
    # Element-wise constructor, matrix constructor and createFromMatrix agree.
    J = sinew.SpatialRigidBodyInertia(I.m, I.h, I.Ixx, I.Iyx, I.Iyy, I.Izx, I.Izy, I.Izz)
    assert_allclose(J.toMatrix(), M, atol=1e-13)
    K = sinew.SpatialRigidBodyInertia(mass, mass * com, I_origin)
    assert_allclose(K.toMatrix(), M, atol=1e-13)
    L = sinew.SpatialRigidBodyInertia()
    assert L.m == 0.
    L.createFromMatrix(M)
    assert_allclose(L.toMatrix(), M, atol=1e-13)
    assert_allclose((I + K).toMatrix(), 2. * M, atol=1e-12)
    # Every field can be written.
    L.m, L.Ixx, L.Iyx, L.Iyy, L.Izx, L.Izy, L.Izz = 1., 2., 0.1, 3., 0.2, 0.3, 4.
    L.h = (0.5, 0.6, 0.7)
    assert_allclose(L.inertia(), [[2., 0.1, 0.2], [0.1, 3., 0.3], [0.2, 0.3, 4.]])
    assert_allclose(L.h, [0.5, 0.6, 0.7])
    assert "SpatialRigidBodyInertia(m=1" in repr(L)
    # Transforming the inertia: X^* I X^-1 and back.
    X = random_transform()
    Xm = X.toMatrix()
    assert_allclose(X.apply(I).toMatrix(), X.toMatrixAdjoint() @ M @ np.linalg.inv(Xm), atol=1e-11)
    assert_allclose(X.applyTranspose(X.apply(I)).toMatrix(), M, atol=1e-11)


def test_quaternion_conversions_round_trip():
    E = random_rotation()
    quat = sinew.Quaternion.fromMatrix(E)
    assert len(quat) == 4
    assert quat[3] >= 0.
    assert_allclose(quat.toMatrix(), E, atol=1e-13)
    assert_allclose(np.asarray(quat), quat.toNumpy())
    assert np.asarray(quat, dtype=np.float32).dtype == np.float32
    same = sinew.Quaternion(quat.toNumpy())
    assert_array_equal(same.toNumpy(), quat.toNumpy())
    assert_array_equal(sinew.Quaternion.fromPythonArray(list(quat.toNumpy())).toNumpy(), quat.toNumpy())
    assert_allclose(sinew.Quaternion.fromPythonMatrix(E).toNumpy(), quat.toNumpy())
    assert_array_equal(sinew.Quaternion().toNumpy(), [0., 0., 0., 1.])
    x, y, z, w = quat.toNumpy()
    q2 = sinew.Quaternion(x, y, z, w)
    q2[0] = -x
    assert q2[0] == -x and q2[-1] == w
    with pytest.raises(IndexError):
        q2[4]
    with pytest.raises(IndexError):
        q2[5] = 1.
    assert "Quaternion([" in repr(q2)


def test_quaternion_rotations():
    axis, angle = np.array([0.3, -0.5, 0.8]), 0.7
    unit = axis / np.linalg.norm(axis)
    quat = sinew.Quaternion.fromAxisAngle(axis, angle)
    assert_allclose(quat.toMatrix(), sinew.Xrot(angle, unit).E, atol=1e-14)
    gl = sinew.Quaternion.fromGLRotate(math.degrees(angle), *unit)
    assert_allclose(gl.toNumpy(), quat.toNumpy(), atol=1e-15)
    v = RNG.standard_normal(3)
    assert_allclose(quat.rotate(v), quat.toMatrix() @ v, atol=1e-14)
    assert_allclose((quat * quat.conjugate()).toNumpy(), [0., 0., 0., 1.], atol=1e-15)
    assert_allclose((quat * 2.).toNumpy(), 2. * quat.toNumpy())
    # Composition: the matrices multiply in the coordinate-transform convention.
    other = sinew.Quaternion.fromAxisAngle([1., 0., 0.], -0.4)
    assert_allclose((quat * other).toMatrix(), other.toMatrix() @ quat.toMatrix(), atol=1e-14)
    angles = np.array([0.3, -0.2, 0.9])
    assert_allclose(sinew.Quaternion.fromZYXAngles(angles).toMatrix(),
                    sinew.rotx(angles[2]) @ sinew.roty(angles[1]) @ sinew.rotz(angles[0]), atol=1e-14)
    assert_allclose(sinew.Quaternion.fromYXZAngles(angles).toMatrix(),
                    sinew.rotz(angles[2]) @ sinew.rotx(angles[1]) @ sinew.roty(angles[0]), atol=1e-14)
    assert_allclose(sinew.Quaternion.fromXYZAngles(angles).toMatrix(),
                    sinew.rotx(angles[0]) @ sinew.roty(angles[1]) @ sinew.rotz(angles[2]), atol=1e-14)
    half = sinew.Quaternion().slerp(0.5, quat)
    assert_allclose(half.toNumpy(), sinew.Quaternion.fromAxisAngle(axis, angle / 2.).toNumpy(),
                    atol=1e-14)
    assert_allclose(sinew.Quaternion().slerp(0.5, quat.toNumpy()).toNumpy(), half.toNumpy())
    omega = np.array([0.2, 0.1, -0.3])
    stepped = quat.timeStep(omega, 0.1)
    turn = sinew.Quaternion.fromAxisAngle(omega, 0.1 * np.linalg.norm(omega))
    assert_allclose(stepped.toNumpy(), (turn * quat).toNumpy(), atol=1e-15)
    assert_array_equal(quat.timeStep(np.zeros(3), 0.1).toNumpy(), quat.toNumpy())
    qdot = quat.omegaToQDot(omega)
    x, y, z, w = quat.toNumpy()
    G = 0.5 * np.array([[w, -z, y], [z, w, -x], [-y, x, w], [-x, -y, -z]])
    assert_allclose(qdot, G @ omega, atol=1e-15)


def test_rotation_and_transform_functions():
    a = 0.37
    c, s = math.cos(a), math.sin(a)
    assert_allclose(sinew.rotx(a), [[1, 0, 0], [0, c, s], [0, -s, c]], atol=1e-15)
    assert_allclose(sinew.roty(a), [[c, 0, -s], [0, 1, 0], [s, 0, c]], atol=1e-15)
    assert_allclose(sinew.rotz(a), [[c, s, 0], [-s, c, 0], [0, 0, 1]], atol=1e-15)
    h, rate = 1e-7, 0.8
    for rot, rotdot in ((sinew.rotx, sinew.rotxdot), (sinew.roty, sinew.rotydot),
                        (sinew.rotz, sinew.rotzdot)):
        numeric = (rot(a + h * rate) - rot(a - h * rate)) / (2. * h)
        assert_allclose(rotdot(a, rate), numeric, atol=1e-8)
    assert_allclose(sinew.Xrotx(a).E, sinew.rotx(a))
    assert_allclose(sinew.Xroty(a).E, sinew.roty(a))
    assert_allclose(sinew.Xrotz(a).E, sinew.rotz(a))
    assert_allclose(sinew.Xrot(a, [1., 0., 0.]).E, sinew.rotx(a), atol=1e-15)
    r = np.array([0.1, -0.4, 2.])
    assert_array_equal(sinew.Xtrans(r).r, r)
    assert_allclose(sinew.Xtrans_mat(r), sinew.Xtrans(r).toMatrix())
    assert_allclose(sinew.Xrotx_mat(a), sinew.Xrotx(a).toMatrix())
    assert_allclose(sinew.Xroty_mat(a), sinew.Xroty(a).toMatrix())
    assert_allclose(sinew.Xrotz_mat(a), sinew.Xrotz(a).toMatrix())
    zyx = np.array([0.3, -0.7, 1.1])
    expected = (sinew.Xrotz_mat(zyx[0]) @ sinew.Xroty_mat(zyx[1]) @ sinew.Xrotx_mat(zyx[2])
                @ sinew.Xtrans_mat(r))
    assert_allclose(sinew.XtransRotZYXEuler(r, zyx), expected, atol=1e-14)


def test_cross_products_and_utilities():
    v1, v2 = RNG.standard_normal(6), RNG.standard_normal(6)
    w, u = v1[:3], v1[3:]
    crossm = np.block([[skew(w), np.zeros((3, 3))], [skew(u), skew(w)]])
    assert_allclose(sinew.crossm(v1), crossm, atol=1e-15)
    assert_allclose(sinew.crossm(v1, v2), crossm @ v2, atol=1e-14)
    assert_allclose(sinew.crossf(v1), -crossm.T, atol=1e-15)
    assert_allclose(sinew.crossf(v1, v2), -crossm.T @ v2, atol=1e-14)
    assert_allclose(sinew.VectorCrossMatrix(w) @ u, np.cross(w, u), atol=1e-15)
    A = RNG.standard_normal((3, 3))
    inertia, mass, com = A @ A.T, 3., RNG.standard_normal(3)
    assert_allclose(sinew.parallel_axis(inertia, mass, com),
                    inertia + mass * (com @ com * np.eye(3) - np.outer(com, com)), atol=1e-13)
    # The rotation vector of a coordinate transform E is minus that of the active rotation.
    R = sinew.Xrot(0.6, np.array([1., 2., 2.]) / 3.).E
    assert_allclose(sinew.CalcAngularVelocityfromMatrix(R), -0.6 * np.array([1., 2., 2.]) / 3.,
                    atol=1e-12)
    assert_allclose(sinew.calc_angular_velocity_from_matrix(R), sinew.CalcAngularVelocityfromMatrix(R))


def test_euler_angle_rates_match_finite_differences():
    angles, rates, accels = np.array([0.4, -0.3, 0.8]), np.array([0.5, 0.2, -0.7]), np.array(
        [0.1, -0.3, 0.2])

    def E(zyx):
        return sinew.rotx(zyx[2]) @ sinew.roty(zyx[1]) @ sinew.rotz(zyx[0])

    h = 1e-6
    Edot = (E(angles + h * rates) - E(angles - h * rates)) / (2. * h)
    # Body-frame angular velocity: skew(omega) = -Edot E^T.
    omega_skew = -Edot @ E(angles).T
    omega = np.array([omega_skew[2, 1], omega_skew[0, 2], omega_skew[1, 0]])
    assert_allclose(sinew.angular_velocity_from_angle_rates(angles, rates), omega, atol=1e-8)
    assert_allclose(sinew.global_angular_velocity_from_rates(angles, rates), E(angles).T @ omega,
                    atol=1e-8)

    def body_omega(t):
        return sinew.angular_velocity_from_angle_rates(angles + t * rates + 0.5 * t * t * accels,
                                                       rates + t * accels)

    numeric = (body_omega(h) - body_omega(-h)) / (2. * h)
    assert_allclose(sinew.angular_acceleration_from_angle_rates(angles, rates, accels), numeric,
                    atol=1e-7)


def test_linear_solve():
    A = RNG.standard_normal((5, 5)) + 5. * np.eye(5)
    b = RNG.standard_normal(5)
    x = np.zeros(5)
    assert sinew.LinSolveGaussElimPivot(A, b, x)
    assert_allclose(x, np.linalg.solve(A, b), atol=1e-12)
    assert_allclose(sinew.lin_solve_gauss_elim_pivot(A, b), x)
    assert sinew.lin_solve_gauss_elim_pivot(np.zeros((2, 2)), np.ones(2)) is None
    assert not sinew.LinSolveGaussElimPivot(np.zeros((2, 2)), np.ones(2), np.zeros(2))
