"""The module's results equal the C++ library's on the URDF models of data/models: the same
states are evaluated by tests/python/reference_values.cc (printed with 17 digits) and through
Python."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

import sinew

# The same code runs on the same inputs; only the decimal round trip of the printed values
# separates the two, so the results must agree to the last bits.
TIGHT = dict(rtol=1e-13, atol=1e-13)


def reference_models(reference):
    models = reference["models"]
    if not models:
        # The models ship with the repository (data/models): none found is a failure.
        pytest.fail("the reference program found none of the URDF models of data/models")
    return models


@pytest.mark.skipif(not sinew.HAS_URDFREADER, reason="built without the URDF reader")
def test_models_match_cpp(reference, models_dir):
    sinew.SetURDFWarningHandler(None)
    names = []
    for entry in reference_models(reference):
        name = entry["name"]
        names.append(name)
        model = sinew.load_urdf(models_dir / (name + ".urdf"), entry["floating_base"] == "true")
        assert (model.q_size, model.qdot_size) == (entry["q_size"], entry["qdot_size"]), name
        q, qdot, qddot, tau = (np.array(entry[key]) for key in ("q", "qdot", "qddot", "tau"))
        body, point = int(entry["body_id"]), np.array(entry["point"])

        def check(key, value):
            assert_allclose(value, np.array(entry[key], dtype=float), err_msg=name + ": " + key, **TIGHT)

        check("forward_dynamics", sinew.forward_dynamics(model, q, qdot, tau))
        out = np.zeros(model.qdot_size)
        sinew.ForwardDynamics(model, q, qdot, tau, out)
        check("forward_dynamics", out)
        check("inverse_dynamics", sinew.inverse_dynamics(model, q, qdot, qddot))
        check("nonlinear_effects", sinew.nonlinear_effects(model, q, qdot))
        check("minv_times_tau", sinew.calc_minv_times_tau(model, q, tau))
        check("crba", sinew.composite_rigid_body_algorithm(model, q))
        check("point_jacobian", sinew.calc_point_jacobian(model, q, body, point))
        check("body_spatial_jacobian", sinew.calc_body_spatial_jacobian(model, q, body))
        check("body_to_base", sinew.calc_body_to_base_coordinates(model, q, body, point))
        check("world_orientation", sinew.calc_body_world_orientation(model, q, body))
        check("point_velocity", sinew.calc_point_velocity(model, q, qdot, body, point))
        check("point_acceleration", sinew.calc_point_acceleration(model, q, qdot, qddot, body, point))
        com = sinew.calc_center_of_mass(model, q, qdot)
        check("mass", com.mass)
        check("com", com.com)
        check("com_velocity", com.com_velocity)
        check("angular_momentum", com.angular_momentum)
        check("kinetic_energy", sinew.calc_kinetic_energy(model, q, qdot))
        check("potential_energy", sinew.calc_potential_energy(model, q))
        if name == "planar_human12":
            foot = model.GetBodyId("foot")
            cs = sinew.ConstraintSet()
            cs.AddContactConstraint(foot, [-0.05, 0., -0.08], [1., 0., 0.], "heel")
            cs.AddContactConstraint(foot, [-0.05, 0., -0.08], [0., 0., 1.], "heel")
            cs.AddContactConstraint(foot, [0.2, 0., -0.08], [0., 0., 1.], "toe")
            cs.Bind(model)
            check("contact_qddot", sinew.forward_dynamics_constraints_direct(model, q, qdot, tau, cs))
            check("contact_force", cs.force)
            check("contact_jacobian", sinew.calc_constraints_jacobian(model, q, cs))
    assert "planar_human12" in names


@pytest.mark.skipif(not sinew.HAS_MUSCLE, reason="built without the muscle add-on")
def test_muscle_matches_cpp(reference):
    subject = sinew.SubjectInformation(sinew.GenderSet.Male, sinew.AgeGroupSet.Young18To25, 1.72, 81.7)
    hip = sinew.Millard2016TorqueMuscle(sinew.DataSet.Gymnast, subject, sinew.Gymnast.HipExtension, 0.,
                                        -1., 1., "hip ext")
    samples = reference["muscle"]["samples"]
    assert samples
    for sample in samples:
        angle, velocity, activation = sample["angle"], sample["velocity"], sample["activation"]
        assert_allclose(hip.calcJointTorque(angle, velocity, activation), sample["torque"], **TIGHT)
        info = hip.calcTorqueMuscleInfo(angle, velocity, activation)
        for key in ("DjointTorque_DjointAngle", "DjointTorque_DjointAngularVelocity",
                    "fiberPassiveTorqueAngleMultiplier"):
            assert_allclose(getattr(info, key), sample[key], err_msg=key, **TIGHT)
