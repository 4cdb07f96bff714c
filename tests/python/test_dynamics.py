"""Kinematics, dynamics and utilities: the two calling forms agree, write-into-output
semantics hold, and the results satisfy the identities that tie the algorithms together."""

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

import sinew

RNG = np.random.default_rng(42)


def random_tree(floating_base):
    """A branched tree with revolute, prismatic, helical, spherical, Euler and emulated joints."""
    model = sinew.Model()
    model.gravity = [0., 0., -9.81]

    def body(k):
        A = RNG.standard_normal((3, 3))
        return sinew.Body(0.5 + k * 0.1, RNG.uniform(-0.1, 0.1, 3), A @ A.T * 0.01 + np.eye(3) * 0.01)

    parent = 0
    if floating_base:
        parent = model.AddBody(0, sinew.SpatialTransform(), sinew.Joint(sinew.JointTypeFloatingBase),
                               body(0), "base")
    joints = [sinew.Joint(sinew.JointTypeRevoluteX), sinew.Joint(sinew.JointTypePrismatic, [0., 0., 1.]),
              sinew.Joint([0., 1., 0., 0., 0., 0.05]), sinew.Joint(sinew.JointTypeSpherical),
              sinew.Joint(sinew.JointTypeEulerZYX),
              sinew.Joint([1., 0., 0., 0., 0., 0.], [0., 0., 1., 0., 0., 0.]),
              sinew.Joint(sinew.JointTypeRevolute, [0.6, 0.8, 0.])]
    ids = [parent]
    for k, joint in enumerate(joints):
        parent_id = ids[RNG.integers(0, len(ids))]
        frame = sinew.Xtrans(RNG.uniform(-0.3, 0.3, 3)) * sinew.Xrotz(RNG.uniform(-1., 1.))
        ids.append(model.AddBody(parent_id, frame, joint, body(k + 1), "body%d" % k))
    return model, ids[1:]


def random_state(model):
    q = RNG.uniform(-0.8, 0.8, model.q_size)
    for joint_id, joint in enumerate(model.mJoints):
        if joint.mJointType == sinew.JointTypeSpherical:
            axis = RNG.standard_normal(3)
            model.SetQuaternion(joint_id, sinew.Quaternion.fromAxisAngle(axis, RNG.uniform(-1., 1.)), q)
    return q, RNG.standard_normal(model.qdot_size), RNG.standard_normal(model.qdot_size)


@pytest.fixture(params=[False, True], ids=["fixed base", "floating base"])
def tree(request):
    model, ids = random_tree(request.param)
    return model, ids, random_state(model)


def test_forward_and_inverse_dynamics_agree(tree):
    model, _, (q, qdot, tau) = tree
    n = model.qdot_size
    qddot = np.zeros(n)
    result = sinew.ForwardDynamics(model, q, qdot, tau, qddot)
    assert result is None
    assert_array_equal(qddot, sinew.forward_dynamics(model, q, qdot, tau))
    tau_id = np.zeros(n)
    sinew.InverseDynamics(model, q, qdot, qddot, tau_id)
    assert_allclose(tau_id, tau, atol=1e-10)
    assert_array_equal(tau_id, sinew.inverse_dynamics(model, q, qdot, qddot))
    H = np.zeros((n, n))
    sinew.CompositeRigidBodyAlgorithm(model, q, H)
    assert_array_equal(H, sinew.composite_rigid_body_algorithm(model, q))
    assert_allclose(H, H.T, atol=1e-12)
    assert np.all(np.linalg.eigvalsh(H) > 0.)
    C = np.zeros(n)
    sinew.NonlinearEffects(model, q, qdot, C)
    assert_array_equal(C, sinew.nonlinear_effects(model, q, qdot))
    assert_allclose(C, sinew.inverse_dynamics(model, q, qdot, np.zeros(n)), atol=1e-12)
    assert_allclose(H @ qddot + C, tau, atol=1e-10)
    minv = np.zeros(n)
    sinew.CalcMInvTimesTau(model, q, tau - C, minv)
    assert_allclose(minv, qddot, atol=1e-10)
    assert_array_equal(minv, sinew.calc_minv_times_tau(model, q, tau - C))
    for solver in (sinew.LinearSolverPartialPivLU, sinew.LinearSolverColPivHouseholderQR,
                   sinew.LinearSolverHouseholderQR, sinew.LinearSolverLLT):
        lagrangian = np.zeros(n)
        H_out, C_out = np.zeros((n, n)), np.zeros(n)
        sinew.ForwardDynamicsLagrangian(model, q, qdot, tau, lagrangian, solver, None, H_out, C_out)
        assert_allclose(lagrangian, qddot, atol=1e-9)
        assert_allclose(H_out, H, atol=1e-12)
        assert_allclose(C_out, C, atol=1e-12)
        assert_allclose(sinew.forward_dynamics_lagrangian(model, q, qdot, tau, solver), qddot, atol=1e-9)
    sinew.ForwardDynamicsLagrangian(model, q, qdot, tau, lagrangian)
    assert_allclose(lagrangian, qddot, atol=1e-9)


def test_external_forces_act_through_the_jacobian(tree):
    model, ids, (q, qdot, tau) = tree
    n, nb = model.qdot_size, len(model.mBodies)
    body = ids[-1]
    # A pure force at the origin of the base, acting on one body: tau_ext = J^T f.
    f_ext = np.zeros((nb, 6))
    force = np.array([1.5, -2., 0.7])
    f_ext[body, 3:] = force
    point_in_body = sinew.CalcBaseToBodyCoordinates(model, q, body, np.zeros(3))
    G = sinew.calc_point_jacobian(model, q, body, point_in_body)
    expected = sinew.inverse_dynamics(model, q, qdot, np.zeros(n)) - G.T @ force
    assert_allclose(sinew.inverse_dynamics(model, q, qdot, np.zeros(n), f_ext), expected, atol=1e-10)
    assert_allclose(sinew.nonlinear_effects(model, q, qdot, f_ext), expected, atol=1e-10)
    tau_out, C_out = np.zeros(n), np.zeros(n)
    sinew.InverseDynamics(model, q, qdot, np.zeros(n), tau_out, f_ext)
    sinew.NonlinearEffects(model, q, qdot, C_out, list(f_ext))
    assert_allclose(tau_out, expected, atol=1e-10)
    assert_allclose(C_out, expected, atol=1e-10)
    qddot = sinew.forward_dynamics(model, q, qdot, tau, f_ext)
    assert_allclose(sinew.inverse_dynamics(model, q, qdot, qddot, f_ext), tau, atol=1e-10)
    out = np.zeros(n)
    sinew.ForwardDynamics(model, q, qdot, tau, out, f_ext)
    assert_array_equal(out, qddot)
    assert_allclose(sinew.forward_dynamics_lagrangian(model, q, qdot, tau, f_ext=f_ext), qddot,
                    atol=1e-9)


def test_outputs_are_written_in_place_and_in_any_layout(tree):
    model, ids, (q, qdot, tau) = tree
    n = model.qdot_size
    qddot = np.full(n, np.nan)
    address = qddot.__array_interface__["data"][0]
    sinew.ForwardDynamics(model, q, qdot, tau, qddot)
    assert qddot.__array_interface__["data"][0] == address
    assert np.all(np.isfinite(qddot))
    # CRBA writes only the entries of coupled joints, as in C++: others keep their value.
    H_marked = np.full((n, n), 7.)
    sinew.CompositeRigidBodyAlgorithm(model, q, H_marked)
    H = sinew.composite_rigid_body_algorithm(model, q)
    coupled = H != 0.
    assert_array_equal(H_marked[coupled], H[coupled])
    # Fortran-ordered outputs get the same values.
    G_c = np.zeros((3, n))
    G_f = np.zeros((3, n), order="F")
    sinew.CalcPointJacobian(model, q, ids[-1], [0.1, 0., 0.], G_c)
    sinew.CalcPointJacobian(model, q, ids[-1], [0.1, 0., 0.], G_f)
    assert_array_equal(G_c, G_f)
    # Inputs may be lists, integer arrays, strided views or float32.
    wide = np.zeros((model.q_size, 2))
    wide[:, 0] = q
    assert_array_equal(sinew.forward_dynamics(model, wide[:, 0], list(qdot), tau.astype(np.float64)),
                       sinew.forward_dynamics(model, q, qdot, tau))
    assert_array_equal(sinew.calc_body_to_base_coordinates(model, q, ids[0], np.array([1, 2, 3])),
                       sinew.calc_body_to_base_coordinates(model, q, ids[0], [1., 2., 3.]))


def test_kinematics(tree):
    model, ids, (q, qdot, qddot) = tree
    n = model.qdot_size
    body = ids[-1]
    point = np.array([0.05, -0.1, 0.2])
    base = sinew.CalcBodyToBaseCoordinates(model, q, body, point)
    assert_array_equal(base, sinew.calc_body_to_base_coordinates(model, q, body, point))
    assert_allclose(sinew.CalcBaseToBodyCoordinates(model, q, body, base), point, atol=1e-13)
    assert_allclose(sinew.calc_base_to_body_coordinates(model, q, body, base, False), point,
                    atol=1e-13)
    E = sinew.CalcBodyWorldOrientation(model, q, body)
    assert_array_equal(E, sinew.calc_body_world_orientation(model, q, body))
    assert_allclose(E @ E.T, np.eye(3), atol=1e-13)
    G = np.zeros((3, n))
    sinew.CalcPointJacobian(model, q, body, point, G)
    assert_array_equal(G, sinew.calc_point_jacobian(model, q, body, point))
    velocity = sinew.CalcPointVelocity(model, q, qdot, body, point)
    assert_array_equal(velocity, sinew.calc_point_velocity(model, q, qdot, body, point))
    assert_allclose(G @ qdot, velocity, atol=1e-12)
    G6 = np.zeros((6, n))
    sinew.CalcPointJacobian6D(model, q, body, point, G6)
    assert_array_equal(G6, sinew.calc_point_jacobian_6d(model, q, body, point))
    velocity6 = sinew.CalcPointVelocity6D(model, q, qdot, body, point)
    assert_array_equal(velocity6, sinew.calc_point_velocity_6d(model, q, qdot, body, point))
    assert_allclose(G6 @ qdot, velocity6, atol=1e-12)
    assert_allclose(G6[3:], G, atol=1e-14)
    B = np.zeros((6, n))
    sinew.CalcBodySpatialJacobian(model, q, body, B)
    assert_array_equal(B, sinew.calc_body_spatial_jacobian(model, q, body))
    sinew.UpdateKinematics(model, q, qdot, qddot)
    assert_allclose(B @ qdot, model.v[body], atol=1e-12)
    # Point acceleration = J qddot + Jdot qdot, with Jdot qdot = acceleration at qddot = 0.
    acceleration = sinew.CalcPointAcceleration(model, q, qdot, qddot, body, point)
    assert_array_equal(acceleration, sinew.calc_point_acceleration(model, q, qdot, qddot, body, point))
    bias = sinew.calc_point_acceleration(model, q, qdot, np.zeros(n), body, point)
    assert_allclose(acceleration, G @ qddot + bias, atol=1e-11)
    acceleration6 = sinew.CalcPointAcceleration6D(model, q, qdot, qddot, body, point)
    assert_array_equal(acceleration6,
                       sinew.calc_point_acceleration_6d(model, q, qdot, qddot, body, point))
    assert_allclose(acceleration6[3:], acceleration, atol=1e-12)
    # The custom update gives the same state as the full one, level by level.
    sinew.UpdateKinematicsCustom(model, q)
    assert_allclose(sinew.calc_body_to_base_coordinates(model, q, body, point, False), base, atol=1e-14)
    sinew.UpdateKinematicsCustom(model, q, qdot)
    assert_allclose(sinew.calc_point_velocity(model, q, qdot, body, point, False), velocity, atol=1e-13)
    sinew.update_kinematics_custom(model, q, qdot, qddot)
    assert_allclose(sinew.calc_point_acceleration(model, q, qdot, qddot, body, point, False),
                    acceleration, atol=1e-12)
    sinew.update_kinematics(model, q, qdot, qddot)
    full = model.a
    # qddot alone reuses the position and velocity state of the last update.
    sinew.update_kinematics_custom(model, q, qdot, np.zeros(n))
    assert np.abs(model.a - full).max() > 1e-6
    sinew.update_kinematics_custom(model, None, None, qddot)
    assert_allclose(model.a, full, atol=1e-12)


def test_inverse_kinematics():
    model = sinew.Model()
    body = sinew.Body(1., [0.5, 0., 0.], np.eye(3) * 0.05)
    ids = []
    for _ in range(3):
        ids.append(model.AppendBody(sinew.Xtrans([1. if ids else 0., 0., 0.]),
                                    sinew.Joint(sinew.JointTypeRevoluteZ), body))
    q_init = np.array([0.3, 0.4, 0.2])
    target = np.array([1.6, 1.2, 0.])
    q_res = np.zeros(3)
    point = [1., 0., 0.]
    assert sinew.InverseKinematics(model, q_init, [ids[-1]], [point], [target], q_res)
    assert_allclose(sinew.calc_body_to_base_coordinates(model, q_res, ids[-1], point), target, atol=1e-10)
    q_py, converged = sinew.inverse_kinematics(model, q_init, [ids[-1]], [point], [target])
    assert converged
    assert_array_equal(q_py, q_res)
    cs = sinew.InverseKinematicsConstraintSet()
    assert cs.AddPointConstraint(ids[-1], point, target) == 0
    cs.dlambda = 0.05
    cs.max_steps = 500
    cs.step_tol = 1e-13
    cs.constraint_tol = 1e-12
    assert (cs.dlambda, cs.max_steps, cs.step_tol, cs.constraint_tol) == (0.05, 500, 1e-13, 1e-12)
    q_cs = np.zeros(3)
    assert sinew.InverseKinematics(model, q_init, cs, q_cs)
    assert cs.num_constraints == 3 and cs.num_steps > 0  # rows
    assert cs.error_norm < 1e-9 and cs.delta_q_norm >= 0.
    assert cs.J.shape == (3, 3) and cs.e.shape == (3,)
    assert cs.constraint_type == [sinew.InverseKinematicsConstraintSet.ConstraintTypePosition]
    assert cs.body_ids == [ids[-1]]
    assert_array_equal(cs.body_points, [point])
    assert_array_equal(cs.target_positions, [target])
    assert cs.constraint_row_index == [0]
    assert_allclose(sinew.calc_body_to_base_coordinates(model, q_cs, ids[-1], point), target, atol=1e-9)
    q_cs2 = np.zeros(3)
    assert sinew.InverseKinematicsCS(model, q_init, cs, q_cs2)
    q_py2, converged = sinew.inverse_kinematics(model, q_init, cs)
    assert converged
    assert_allclose(q_py2, q_cs2)
    # The other constraint kinds, on a reachable configuration.
    q_goal = np.array([0.5, -0.3, 0.4])
    goal_point = sinew.calc_body_to_base_coordinates(model, q_goal, ids[-1], point)
    goal_orientation = sinew.calc_body_world_orientation(model, q_goal, ids[-1])
    assert cs.ClearConstraints() == 0
    cs.AddPointConstraintXY(ids[-1], point, goal_point)
    cs.AddPointConstraintZ(ids[1], point, [0., 0., 0.])
    cs.AddOrientationConstraint(ids[-1], goal_orientation)
    assert cs.target_orientations.shape == (3, 3, 3)
    assert_allclose(cs.target_orientations[2], goal_orientation)
    q_res, _ = sinew.inverse_kinematics(model, q_init, cs)
    assert_allclose(sinew.calc_body_to_base_coordinates(model, q_res, ids[-1], point)[:2],
                    goal_point[:2], atol=1e-8)
    cs.ClearConstraints()
    cs.AddFullConstraint(ids[-1], point, goal_point, goal_orientation)
    q_res, converged = sinew.inverse_kinematics(model, q_init, cs)
    assert converged
    assert_allclose(sinew.calc_body_world_orientation(model, q_res, ids[-1]), goal_orientation,
                    atol=1e-8)
    cs.ClearConstraints()
    com_target = sinew.calc_center_of_mass(model, q_goal, np.zeros(3)).com
    cs.AddPointConstraintCoMXY(ids[0], com_target)
    q_res, _ = sinew.inverse_kinematics(model, q_init, cs)
    assert_allclose(sinew.calc_center_of_mass(model, q_res, np.zeros(3)).com[:2], com_target[:2],
                    atol=1e-8)


def test_utilities(tree):
    model, ids, (q, qdot, qddot) = tree
    n = model.qdot_size
    com, com_velocity = np.zeros(3), np.zeros(3)
    com_acceleration, momentum, momentum_rate = np.zeros(3), np.zeros(3), np.zeros(3)
    mass = sinew.CalcCenterOfMass(model, q, qdot, qddot, com, com_velocity, com_acceleration,
                                  momentum, momentum_rate)
    assert_allclose(mass, sum(b.mMass for b in model.mBodies) + sum(b.mMass for b in model.mFixedBodies))
    result = sinew.calc_center_of_mass(model, q, qdot, qddot)
    assert result.mass == mass
    for name, value in (("com", com), ("com_velocity", com_velocity),
                        ("com_acceleration", com_acceleration), ("angular_momentum", momentum),
                        ("change_of_angular_momentum", momentum_rate)):
        assert_array_equal(getattr(result, name), value, err_msg=name)
    assert "CenterOfMass(mass=" in repr(result)
    without = sinew.calc_center_of_mass(model, q, qdot)
    assert without.com_acceleration is None and without.change_of_angular_momentum is None
    assert sinew.CalcCenterOfMass(model, q, qdot, None, com) == mass
    # The centre of mass is the mass-weighted mean of the body centres.
    weighted = sum(b.mMass * sinew.calc_body_to_base_coordinates(model, q, i, b.mCenterOfMass)
                   for i, b in enumerate(model.mBodies) if i > 0)
    assert_allclose(com, weighted / mass, atol=1e-12)
    # Its velocity is the mass-weighted mean of the body centres' velocities.
    weighted = sum(b.mMass * sinew.calc_point_velocity(model, q, qdot, i, b.mCenterOfMass)
                   for i, b in enumerate(model.mBodies) if i > 0)
    assert_allclose(com_velocity, weighted / mass, atol=1e-12)
    kinetic = sinew.CalcKineticEnergy(model, q, qdot)
    H = sinew.composite_rigid_body_algorithm(model, q)
    assert_allclose(kinetic, 0.5 * qdot @ H @ qdot, rtol=1e-12)
    assert sinew.calc_kinetic_energy(model, q, qdot) == kinetic
    potential = sinew.CalcPotentialEnergy(model, q)
    assert_allclose(potential, -mass * model.gravity @ com, rtol=1e-12, atol=1e-12)
    assert sinew.calc_potential_energy(model, q) == potential
    zmp = np.zeros(3)
    sinew.CalcZeroMomentPoint(model, q, qdot, qddot, zmp)
    assert_array_equal(zmp, sinew.calc_zero_moment_point(model, q, qdot, qddot))
    assert abs(zmp[2]) < 1e-12
    zmp_shifted = sinew.calc_zero_moment_point(model, q, qdot, qddot, [0., 0., 1.], [0., 0., 0.3])
    assert_allclose(zmp_shifted[2], 0.3, atol=1e-12)
    sinew.CalcZeroMomentPoint(model, q, qdot, qddot, zmp, (0., 0., 1.), (0., 0., 0.3))
    assert_allclose(zmp, zmp_shifted, atol=1e-14)
    hierarchy = sinew.GetModelHierarchy(model)
    assert "body0" in hierarchy and hierarchy == sinew.get_model_hierarchy(model)
    overview = sinew.GetModelDOFOverview(model)
    assert overview == sinew.get_model_dof_overview(model)
    assert len(overview.strip().splitlines()) == n
    origins = sinew.GetNamedBodyOriginsOverview(model)
    assert "body0" in origins and origins == sinew.get_named_body_origins_overview(model)


def test_sparse_factorisation(tree):
    model, _, (q, qdot, _) = tree
    n = model.qdot_size
    H = sinew.composite_rigid_body_algorithm(model, q)
    L = H.copy()
    sinew.SparseFactorizeLTL(model, L)
    assert_array_equal(L, sinew.sparse_factorize_ltl(model, H))
    assert_allclose(L.T @ L, H, atol=1e-12)
    x = RNG.standard_normal(n)
    for rbdl, python, expected in ((sinew.SparseMultiplyHx, sinew.sparse_multiply_hx, H @ x),
                                   (sinew.SparseMultiplyLx, sinew.sparse_multiply_lx, L @ x),
                                   (sinew.SparseMultiplyLTx, sinew.sparse_multiply_ltx, L.T @ x),
                                   (sinew.SparseSolveLx, sinew.sparse_solve_lx, np.linalg.solve(L, x)),
                                   (sinew.SparseSolveLTx, sinew.sparse_solve_ltx,
                                    np.linalg.solve(L.T, x))):
        value = x.copy()
        rbdl(model, L, value)
        assert_allclose(value, expected, rtol=1e-10, atol=1e-10)
        assert_array_equal(python(model, L, x), value)
    # RBDL declares these without x and never implemented them.
    for unimplemented in (sinew.SparseMultiplyHx, sinew.SparseMultiplyLx, sinew.SparseMultiplyLTx):
        with pytest.raises(sinew.RBDLMissingImplementationError):
            unimplemented(model, L)
        with pytest.raises(NotImplementedError):
            unimplemented(model, L)
