"""ConstraintSet, the constrained forward and inverse dynamics, impulses and assembly."""

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

import sinew

GRAVITY = 9.81
HEEL = np.array([-0.05, 0., -0.08])
TOE = np.array([0.2, 0., -0.08])


def planar_leg():
    """Pelvis on a planar floating joint (x, z, pitch) with thigh, shank and foot."""
    model = sinew.Model()
    model.gravity = [0., 0., -GRAVITY]
    planar = sinew.Joint([0., 0., 0., 1., 0., 0.], [0., 0., 0., 0., 0., 1.], [0., 1., 0., 0., 0., 0.])
    pelvis = model.AddBody(0, sinew.Xtrans([0., 0., 0.9]), planar,
                           sinew.Body(10., [0., 0., 0.1], np.diag([0.1, 0.1, 0.1])), "pelvis")
    thigh = model.AddBody(pelvis, sinew.SpatialTransform(), sinew.Joint(sinew.JointTypeRevoluteY),
                          sinew.Body(7., [0., 0., -0.2], np.diag([0.1, 0.1, 0.02])), "thigh")
    shank = model.AddBody(thigh, sinew.Xtrans([0., 0., -0.42]), sinew.Joint(sinew.JointTypeRevoluteY),
                          sinew.Body(3., [0., 0., -0.2], np.diag([0.05, 0.05, 0.01])), "shank")
    foot = model.AddBody(shank, sinew.Xtrans([0., 0., -0.4]), sinew.Joint(sinew.JointTypeRevoluteY),
                         sinew.Body(1., [0.05, 0., -0.05], np.diag([0.005, 0.005, 0.005])), "foot")
    return model, foot


def standing(model, foot):
    cs = sinew.ConstraintSet()
    assert cs.AddContactConstraint(foot, HEEL, [1., 0., 0.], "heel", 7) == 0
    assert cs.AddContactConstraint(foot, HEEL, [0., 0., 1.], "heel", 7) == 1
    assert cs.AddContactConstraint(foot, TOE, [0., 0., 1.], "toe") == 2
    assert cs.Bind(model)
    return cs


@pytest.fixture
def leg():
    model, foot = planar_leg()
    q = np.array([0., 0., 0.1, -0.5, 0.9, -0.5])
    cs = standing(model, foot)
    return model, foot, cs, q


def test_solvers_agree_and_satisfy_the_equations_of_motion(leg):
    model, foot, cs, q = leg
    n = model.qdot_size
    rng = np.random.default_rng(5)
    qdot, tau = rng.standard_normal(n), rng.standard_normal(n) * 5.
    results = {}
    for name, rbdl, python in (
            ("direct", sinew.ForwardDynamicsConstraintsDirect, sinew.forward_dynamics_constraints_direct),
            ("range space", sinew.ForwardDynamicsConstraintsRangeSpaceSparse,
             sinew.forward_dynamics_constraints_range_space_sparse),
            ("null space", sinew.ForwardDynamicsConstraintsNullSpace,
             sinew.forward_dynamics_constraints_null_space)):
        qddot = np.zeros(n)
        rbdl(model, q, qdot, tau, cs, qddot)
        force = cs.force
        assert_array_equal(python(model, q, qdot, tau, cs), qddot)
        results[name] = (qddot, force)
    qddot = np.zeros(n)
    sinew.ForwardDynamicsContactsKokkevis(model, q, qdot, tau, cs, qddot)
    results["kokkevis"] = (qddot, cs.force)
    assert_array_equal(sinew.forward_dynamics_contacts_kokkevis(model, q, qdot, tau, cs), qddot)
    reference_qddot, reference_force = results["direct"]
    for name, (qddot, force) in results.items():
        assert_allclose(qddot, reference_qddot, atol=1e-9, err_msg=name)
        assert_allclose(force, reference_force, atol=1e-8, err_msg=name)
    # H qdd = tau - C + G^T lambda and G qdd = gamma.
    sinew.CalcConstrainedSystemVariables(model, q, qdot, tau, cs)
    H, C, G, gamma = cs.H, cs.C, cs.G, cs.gamma
    assert G.shape == (3, n) and gamma.shape == (3,)
    assert_allclose(H @ reference_qddot, tau - C + G.T @ reference_force, atol=1e-9)
    assert_allclose(G @ reference_qddot, gamma, atol=1e-10)
    sinew.calc_constrained_system_variables(model, q, qdot, tau, cs, True, None)
    assert_allclose(cs.G, G)
    # The bare linear-algebra kernels give the same solution.
    for solve in (sinew.solve_constrained_system_direct, sinew.solve_constrained_system_null_space):
        qdd, lam = solve(H, G, tau - C, gamma)
        assert_allclose(qdd, reference_qddot, atol=1e-9)
        assert_allclose(lam, reference_force, atol=1e-8)
    qdd, lam = sinew.solve_constrained_system_range_space_sparse(model, H, G, tau - C, gamma)
    assert_allclose(qdd, reference_qddot, atol=1e-9)
    assert_allclose(lam, reference_force, atol=1e-8)
    # External forces enter as in the unconstrained dynamics (on the pelvis: a force on the
    # foot would only change the contact forces, since the foot cannot move).
    f_ext = np.zeros((len(model.mBodies), 6))
    f_ext[model.GetBodyId("pelvis"), 5] = 3.
    with_force = sinew.forward_dynamics_constraints_direct(model, q, qdot, tau, cs, True, f_ext)
    assert np.abs(with_force - reference_qddot).max() > 1e-6
    out = np.zeros(n)
    sinew.ForwardDynamicsConstraintsNullSpace(model, q, qdot, tau, cs, out, True, f_ext)
    assert_allclose(out, with_force, atol=1e-9)


def test_constraint_jacobian_and_errors(leg):
    model, foot, cs, q = leg
    n = model.qdot_size
    G = np.zeros((3, n))
    sinew.CalcConstraintsJacobian(model, q, cs, G)
    assert_array_equal(G, sinew.calc_constraints_jacobian(model, q, cs))
    J = sinew.calc_point_jacobian(model, q, foot, HEEL)
    assert_allclose(G[0], J[0], atol=1e-14)
    assert_allclose(G[1], J[2], atol=1e-14)
    qdot = np.linspace(-1., 1., n)
    err = np.zeros(3)
    sinew.CalcConstraintsVelocityError(model, q, qdot, cs, err)
    assert_allclose(err, G @ qdot, atol=1e-13)
    assert_array_equal(sinew.calc_constraints_velocity_error(model, q, qdot, cs), err)
    position = np.zeros(3)
    sinew.CalcConstraintsPositionError(model, q, cs, position)
    assert_array_equal(sinew.calc_constraints_position_error(model, q, cs), position)
    # Group-level errors are the rows of the set's errors.
    heel = cs.getGroupIndexByName("heel")
    assert_array_equal(cs.calcPositionError(heel, model, q, None, True), position[:2])
    assert_allclose(cs.calcVelocityError(heel, model, q, qdot, None, True), err[:2], atol=1e-13)
    out = np.zeros(2)
    assert cs.calcVelocityError(heel, model, q, qdot, out, True) is out
    assert_allclose(out, err[:2], atol=1e-13)
    out1 = np.zeros(1)
    cs.calcPositionError(cs.getGroupIndexByName("toe"), model, q, out1, True)
    assert_array_equal(out1, position[2:])


def test_constraint_set_groups_and_baumgarte(leg):
    model, foot, cs, q = leg
    assert len(cs) == cs.size() == 3
    assert cs.bound
    assert cs.name == ["heel", "heel", "toe"]
    assert cs.constraintType == [sinew.ConstraintTypeContact] * 3
    heel, toe = cs.getGroupIndexByName("heel"), cs.getGroupIndexByName("toe")
    assert (heel, toe) == (0, 1)
    assert cs.getGroupIndexMax() == 1
    assert cs.getGroupSize(heel) == 2 and cs.getGroupSize(toe) == 1
    assert cs.getGroupType(heel) == sinew.ConstraintTypeContact
    assert cs.getGroupName(toe) == "toe"
    assert cs.getGroupId(heel) == 7 and cs.getGroupIndexById(7) == heel
    assigned = cs.getGroupAssignedId(toe)
    assert cs.getGroupIndexByAssignedId(assigned) == toe
    assert not cs.isBaumgarteStabilizationEnabled(heel)
    cs.enableBaumgarteStabilization(heel)
    assert cs.isBaumgarteStabilizationEnabled(heel)
    cs.disableBaumgarteStabilization(heel)
    assert not cs.isBaumgarteStabilizationEnabled(heel)
    assert_allclose(cs.getBaumgarteStabilizationCoefficients(heel), [10., 10.])
    cs.setBaumgarteTimeConstant(heel, 0.05)
    coefficients = np.zeros(2)
    assert cs.getBaumgarteStabilizationCoefficients(heel, coefficients) is coefficients
    assert_allclose(coefficients, [20., 20.])
    perr, verr = np.array([0.01, -0.02]), np.array([0.3, 0.1])
    expected = -2. * 20. * verr - 20. ** 2 * perr
    assert_allclose(cs.calcBaumgarteStabilizationForces(heel, model, perr, verr), expected)
    out = np.zeros(2)
    cs.calcBaumgarteStabilizationForces(heel, model, perr, verr, out)
    assert_allclose(out, expected)
    cs.SetSolver(sinew.LinearSolverPartialPivLU)
    assert cs.linear_solver == sinew.LinearSolverPartialPivLU
    cs.linear_solver = sinew.LinearSolverHouseholderQR
    assert cs.linear_solver == sinew.LinearSolverHouseholderQR
    assert "rows=3" in repr(cs)
    with pytest.raises(sinew.RBDLInvalidParameterError, match="no such|unknown|not found|name"):
        cs.getGroupIndexByName("nose")


def test_standing_still_with_inverse_dynamics(leg):
    model, foot, cs, q = leg
    n = model.qdot_size
    zero = np.zeros(n)
    cs.SetActuationMap(model, [False, False, False, True, True, True])
    assert sinew.isConstrainedSystemFullyActuated(model, q, zero, cs)
    assert sinew.is_constrained_system_fully_actuated(model, q, zero, cs)
    qddot, tau = np.zeros(n), np.zeros(n)
    sinew.InverseDynamicsConstraints(model, q, zero, zero, cs, qddot, tau)
    qddot_py, tau_py = sinew.inverse_dynamics_constraints(model, q, zero, zero, cs)
    assert_array_equal(qddot_py, qddot)
    assert_array_equal(tau_py, tau)
    assert_allclose(qddot, zero, atol=1e-9)
    assert_allclose(tau[:3], 0., atol=1e-8)
    # The same torques in forward dynamics keep the leg still.
    assert_allclose(sinew.forward_dynamics_constraints_direct(model, q, zero, tau, cs), zero, atol=1e-8)
    # The feet carry the weight: the vertical forces on the foot add up to m g.
    mass = sinew.calc_center_of_mass(model, q, zero).mass
    vertical = 0.
    for group in range(cs.getGroupIndexMax() + 1):
        # Resolved in the root frame, both forces are reported on body 0's coordinates.
        ids, frames, forces = cs.calcForces(group, model, q, zero, True, True)
        assert ids == [0, 0]
        assert len(frames) == 2 and isinstance(frames[0], sinew.SpatialTransform)
        assert forces.shape == (2, 6)
        assert_allclose(forces[0], -forces[1], atol=1e-9)
        vertical += forces[0][5]
    assert_allclose(vertical, mass * GRAVITY, rtol=1e-10)
    ids, frames, body_frame_forces = cs.calcForces(cs.getGroupIndexByName("toe"), model, q, zero)
    assert ids == [foot, 0]
    assert_allclose(frames[0].r, TOE)
    assert_allclose(body_frame_forces[0][3:], frames[0].E.T @ [0., 0., cs.force[2]], atol=1e-9)
    # The relaxed form: torques on the actuated DoFs only, whose accelerations forward dynamics
    # reproduces.
    controls = np.array([0., 0., 0., 0.5, -0.3, 0.2])
    qddot_r, tau_r = np.zeros(n), np.zeros(n)
    sinew.InverseDynamicsConstraintsRelaxed(model, q, zero, controls, cs, qddot_r, tau_r)
    assert_allclose(tau_r[:3], 0., atol=1e-9)
    assert_allclose(sinew.forward_dynamics_constraints_direct(model, q, zero, tau_r, cs), qddot_r,
                    atol=1e-8)
    qddot_rp, tau_rp = sinew.inverse_dynamics_constraints_relaxed(model, q, zero, controls, cs)
    assert_array_equal(tau_rp, tau_r)
    assert_array_equal(qddot_rp, qddot_r)
    # With the errors of the last system evaluation.
    sinew.calc_constrained_system_variables(model, q, zero, tau_r, cs)
    assert cs.err.shape == (3,) and cs.errd.shape == (3,)
    assert_allclose(cs.errd, 0., atol=1e-14)


def test_impulses(leg):
    model, foot, cs, q = leg
    n = model.qdot_size
    qdot_minus = np.array([0.3, -1.2, 0.2, 0.1, -0.3, 0.2])
    kernels = ((sinew.ComputeConstraintImpulsesDirect, sinew.compute_constraint_impulses_direct),
               (sinew.ComputeConstraintImpulsesRangeSpaceSparse,
                sinew.compute_constraint_impulses_range_space_sparse),
               (sinew.ComputeConstraintImpulsesNullSpace, sinew.compute_constraint_impulses_null_space))
    results = []
    for rbdl, python in kernels:
        qdot_plus = np.zeros(n)
        rbdl(model, q, qdot_minus, cs, qdot_plus)
        results.append((qdot_plus, cs.impulse))
        assert_array_equal(python(model, q, qdot_minus, cs), qdot_plus)
    for qdot_plus, impulse in results:
        assert_allclose(qdot_plus, results[0][0], atol=1e-10)
        assert_allclose(impulse, results[0][1], atol=1e-9)
    qdot_plus, impulse = results[0]
    G = sinew.calc_constraints_jacobian(model, q, cs)
    assert_allclose(G @ qdot_plus, 0., atol=1e-12)
    H = sinew.composite_rigid_body_algorithm(model, q)
    assert_allclose(H @ qdot_plus, H @ qdot_minus - G.T @ impulse, atol=1e-10)
    assert qdot_plus @ H @ qdot_plus <= qdot_minus @ H @ qdot_minus
    ids, frames, impulses = cs.calcImpulses(0, model, q, qdot_plus)
    assert impulses.shape == (2, 6) and ids == [foot, 0]
    # The impulse on the foot at the heel is -Lambda along the normals (x and z).
    assert_allclose(frames[0].E @ impulses[0][3:], [-impulse[0], 0., -impulse[1]], atol=1e-9)
    # A desired post-impact velocity of the contacts.
    cs.v_plus = [0., 0.1, 0.]
    assert_allclose(cs.v_plus, [0., 0.1, 0.])
    assert_allclose(G @ sinew.compute_constraint_impulses_direct(model, q, qdot_minus, cs), [0., 0.1, 0.],
                    atol=1e-12)
    with pytest.raises(sinew.RBDLSizeMismatchError, match=r"expected \(3,\)"):
        cs.v_plus = [0., 1.]
    cs.clear()
    assert_array_equal(cs.force, 0.)


def four_bar():
    """Crank (1 m) and rocker (1 m) on pivots 1.5 m apart, joined by a 1.5 m coupler."""
    model = sinew.Model()
    model.gravity = [0., -GRAVITY, 0.]
    link = sinew.Body(1., [0.5, 0., 0.], np.diag([0.01, 0.08, 0.08]))
    coupler = sinew.Body(1., [0.75, 0., 0.], np.diag([0.01, 0.2, 0.2]))
    crank = model.AddBody(0, sinew.SpatialTransform(), sinew.Joint(sinew.JointTypeRevoluteZ), link, "crank")
    bar = model.AddBody(crank, sinew.Xtrans([1., 0., 0.]), sinew.Joint(sinew.JointTypeRevoluteZ), coupler,
                        "coupler")
    rocker = model.AddBody(0, sinew.Xtrans([1.5, 0., 0.]), sinew.Joint(sinew.JointTypeRevoluteZ), link,
                           "rocker")
    cs = sinew.ConstraintSet()
    for axis in ([0., 0., 0., 1., 0., 0.], [0., 0., 0., 0., 1., 0.]):
        cs.AddLoopConstraint(bar, rocker, sinew.Xtrans([1.5, 0., 0.]), sinew.Xtrans([1., 0., 0.]), axis,
                             True, 0.05, "loop", 3)
    assert cs.Bind(model)
    return model, cs


def test_loop_assembly_and_dynamics():
    model, cs = four_bar()
    n = model.qdot_size
    assert cs.getGroupType(0) == sinew.ConstraintTypeLoop and cs.getGroupSize(0) == 2
    q_init = np.array([1.2, -1.0, 1.9])
    weights = np.array([1., 1., 1.])
    q = np.zeros(n)
    assert sinew.CalcAssemblyQ(model, q_init, cs, q, weights)
    assert_allclose(sinew.calc_constraints_position_error(model, q, cs), 0., atol=1e-12)
    q_py, converged = sinew.calc_assembly_q(model, q_init, cs, weights)
    assert converged
    assert_array_equal(q_py, q)
    qdot = np.zeros(n)
    sinew.CalcAssemblyQDot(model, q, np.array([1., 0., 0.]), cs, qdot, weights)
    assert_allclose(sinew.calc_constraints_jacobian(model, q, cs) @ qdot, 0., atol=1e-12)
    assert_array_equal(sinew.calc_assembly_qdot(model, q, np.array([1., 0., 0.]), cs, weights), qdot)
    tau = np.array([0.5, 0., 0.])
    qddot = sinew.forward_dynamics_constraints_direct(model, q, qdot, tau, cs)
    for solve in (sinew.forward_dynamics_constraints_range_space_sparse,
                  sinew.forward_dynamics_constraints_null_space):
        assert_allclose(solve(model, q, qdot, tau, cs), qddot, atol=1e-10)
    ids, frames, forces = cs.calcForces(0, model, q, qdot)
    assert len(ids) == 2 and forces.shape == (2, 6)
    # A copy solves the same system.
    copy = cs.Copy()
    copy.Bind(model)
    assert_allclose(sinew.forward_dynamics_constraints_direct(model, q, qdot, tau, copy), qddot,
                    atol=1e-14)
    with pytest.raises(sinew.RBDLInvalidParameterError):
        cs.AddLoopConstraint(1, 3, sinew.SpatialTransform(), sinew.SpatialTransform(),
                             [0., 0., 0., 1., 0., 0.])
    # Kokkevis handles contact constraints only.
    with pytest.raises(sinew.RBDLError):
        sinew.forward_dynamics_contacts_kokkevis(model, q, qdot, tau, cs)


def test_constraint_errors():
    model, foot = planar_leg()
    unbound = sinew.ConstraintSet()
    unbound.AddContactConstraint(foot, HEEL, [0., 0., 1.])
    q = np.zeros(model.q_size)
    with pytest.raises(sinew.RBDLInvalidParameterError, match="Bind"):
        sinew.forward_dynamics_constraints_direct(model, q, q, q, unbound)
    with pytest.raises(sinew.RBDLInvalidParameterError, match="normal"):
        sinew.ConstraintSet().AddContactConstraint(foot, HEEL, [0., 0., 0.])
    ghost = sinew.ConstraintSet()
    ghost.AddContactConstraint(99, HEEL, [0., 0., 1.], "ghost")
    with pytest.raises(sinew.RBDLInvalidParameterError, match="ghost"):
        ghost.Bind(model)
    twice = sinew.ConstraintSet()
    twice.AddContactConstraint(foot, HEEL, [0., 0., 1.], "first")
    twice.AddContactConstraint(foot, TOE, [0., 0., 1.], "second")
    twice.AddContactConstraint(foot, HEEL, [0., 0., 1.], "again")
    twice.Bind(model)
    # A repeated row: the default ColPivHouseholderQR solves it as RBDL does (the same motion
    # as the direct method); a solver that needs a regular matrix names the row.
    direct = sinew.forward_dynamics_constraints_direct(model, q, q, q, twice)
    null_space = sinew.forward_dynamics_constraints_null_space(model, q, q, q, twice)
    assert np.allclose(null_space, direct, atol=1e-8)
    twice.SetSolver(sinew.LinearSolverPartialPivLU)
    with pytest.raises(sinew.RBDLInvalidParameterError, match="again|row 2"):
        sinew.forward_dynamics_constraints_null_space(model, q, q, q, twice)
    cs = standing(model, foot)
    with pytest.raises(sinew.RBDLSizeMismatchError, match=r"expected \(6,\)"):
        cs.calcPositionError(0, model, q[:2])
    with pytest.raises(sinew.RBDLSizeMismatchError, match=r"expected \(6,\)"):
        cs.calcForces(0, model, q, q[:3])
    with pytest.raises(sinew.RBDLSizeMismatchError, match=r"expected \(3, 6\)"):
        sinew.CalcConstraintsJacobian(model, q, cs, np.zeros((2, 6)))
    with pytest.raises(sinew.RBDLSizeMismatchError, match="argument G"):
        sinew.solve_constrained_system_direct(np.eye(6), np.ones((3, 5)), np.zeros(6), np.zeros(3))
    with pytest.raises(sinew.RBDLSizeMismatchError, match="argument gamma"):
        sinew.solve_constrained_system_null_space(np.eye(6), np.ones((3, 6)), np.zeros(6), np.zeros(2))
    with pytest.raises(sinew.RBDLSizeMismatchError, match="argument c"):
        sinew.solve_constrained_system_range_space_sparse(model, np.eye(6), np.ones((3, 6)),
                                                          np.zeros(5), np.zeros(3))
    with pytest.raises(sinew.RBDLSizeMismatchError, match="square"):
        sinew.solve_constrained_system_direct(np.ones((6, 5)), np.ones((3, 5)), np.zeros(6), np.zeros(3))
