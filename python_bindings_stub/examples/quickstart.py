#!/usr/bin/python3
"""Sinew from Python in five steps: a URDF model, forward dynamics, a Jacobian, a contact
constraint and a muscle.

Run it with Debian's interpreter and the module on PYTHONPATH, e.g. from a build tree:
    PYTHONPATH=build/python /usr/bin/python3 python_bindings_stub/examples/quickstart.py
The planar human model is read from $SINEW_MODELS_DIR (default: the repository's data/models).
"""

import os
import pathlib

import numpy as np

import sinew

REPO = pathlib.Path(__file__).resolve().parents[2]
MODELS = pathlib.Path(os.environ.get("SINEW_MODELS_DIR", REPO / "data" / "models"))

# 1. A model from a URDF file: 12 planar degrees of freedom (pelvis x, z, pitch; joints).
model = sinew.load_urdf(MODELS / "planar_human12.urdf")
print("planar_human12: q_size %d, qdot_size %d, gravity %s" % (model.q_size, model.qdot_size,
                                                                model.gravity))

# 2. Forward dynamics (articulated-body algorithm). Without torques the model falls freely.
q = np.zeros(model.q_size)
qdot = np.zeros(model.qdot_size)
tau = np.zeros(model.qdot_size)
qddot = sinew.forward_dynamics(model, q, qdot, tau)
print("free fall: pelvis vertical acceleration %.4f m/s^2" % qddot[1])
# The RBDL form writes into an array of the caller's:
qddot_rbdl = np.zeros(model.qdot_size)
sinew.ForwardDynamics(model, q, qdot, tau, qddot_rbdl)
assert np.array_equal(qddot, qddot_rbdl)

# 3. The Jacobian of the heel (a point of the foot, in foot coordinates) maps qdot to the
#    heel's velocity in base coordinates.
foot = model.GetBodyId("foot")
heel, toe = np.array([-0.05, 0., -0.08]), np.array([0.2, 0., -0.08])
G = sinew.calc_point_jacobian(model, q, foot, heel)
qdot = np.linspace(-0.5, 0.5, model.qdot_size)
heel_velocity = sinew.calc_point_velocity(model, q, qdot, foot, heel)
assert np.allclose(G @ qdot, heel_velocity)
print("heel velocity %s m/s" % np.round(heel_velocity, 4))

# 4. Standing on heel and toe: contact constraints (lambda in cs.force, N).
cs = sinew.ConstraintSet()
cs.AddContactConstraint(foot, heel, [1., 0., 0.], "heel")
cs.AddContactConstraint(foot, heel, [0., 0., 1.], "heel")
cs.AddContactConstraint(foot, toe, [0., 0., 1.], "toe")
cs.Bind(model)
qdot = np.zeros(model.qdot_size)
qddot = sinew.forward_dynamics_constraints_direct(model, q, qdot, tau, cs)
heel_acceleration = sinew.calc_point_acceleration(model, q, qdot, qddot, foot, heel)
assert np.allclose(heel_acceleration[[0, 2]], 0., atol=1e-9)
mass = sinew.calc_center_of_mass(model, q, qdot).mass
print("contact forces (heel x, heel z, toe z) %s N; vertical sum %.2f N, weight %.2f N" % (
    np.round(cs.force, 2), cs.force[1] + cs.force[2], mass * 9.81))

# 5. A Millard 2016 hip-extensor torque muscle (Gymnast dataset) at 60 % activation.
subject = sinew.SubjectInformation(sinew.GenderSet.Male, sinew.AgeGroupSet.Young18To25, 1.72, 81.7)
hip = sinew.Millard2016TorqueMuscle(sinew.DataSet.Gymnast, subject, sinew.Gymnast.HipExtension,
                                    0., -1., 1., "hip extensors")
for angle in (-0.5, 0., 0.5, 1.0):
    info = hip.calcTorqueMuscleInfo(angle, 0., 0.6)
    print("hip angle %5.2f rad: torque %7.2f N m, d tau / d q %7.2f N m/rad" % (
        angle, info.jointTorque, info.DjointTorque_DjointAngle))
assert hip.calcJointTorque(0., 0., 0.6) > 0.

print("quickstart: ok")
