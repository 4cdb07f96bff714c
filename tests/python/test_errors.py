"""Error mapping: the library's exceptions keep their C++ messages; the module's own argument
checks raise TypeError for wrong types and dtypes and ValueError (RBDLSizeMismatchError) with
the expected shape for wrong shapes."""

import math

import numpy as np
import pytest

import sinew


def two_link_arm():
    """The arm that tests/python/reference_values.cc builds the same way."""
    model = sinew.Model()
    link = sinew.Body(1., [0.5, 0., 0.], [0.01, 0.05, 0.05])
    a = model.AddBody(0, sinew.Xtrans([0., 0., 0.]), sinew.Joint(sinew.JointTypeRevoluteZ), link, "a")
    model.AddBody(a, sinew.Xtrans([1., 0., 0.]), sinew.Joint(sinew.JointTypeRevoluteZ), link, "b")
    return model


def test_exception_hierarchy():
    assert issubclass(sinew.RBDLError, RuntimeError)
    for name, builtin in (("RBDLInvalidParameterError", ValueError), ("RBDLSizeMismatchError", ValueError),
                          ("RBDLDofMismatchError", ValueError),
                          ("RBDLMissingImplementationError", NotImplementedError),
                          ("RBDLInvalidFileError", OSError), ("RBDLFileParseError", ValueError)):
        cls = getattr(sinew, name)
        assert issubclass(cls, sinew.RBDLError) and issubclass(cls, builtin), name
        assert cls.__module__ == "sinew" and cls.__doc__


def messages():
    """The calls of reference_values.cc's errorEntries, made through the module."""
    arm = two_link_arm
    zeros = np.zeros(2)
    nan_q = np.array([0., math.nan])
    calls = {
        "forward_dynamics_qdot_size": lambda: sinew.forward_dynamics(arm(), zeros, np.zeros(1), zeros),
        "forward_dynamics_nan": lambda: sinew.ForwardDynamics(arm(), nan_q, zeros, zeros, np.zeros(2)),
        "get_quaternion": lambda: arm().GetQuaternion(1, zeros),
        "add_body_unknown_parent": lambda: arm().AddBody(
            99, sinew.Xtrans([0., 0., 0.]), sinew.Joint(sinew.JointTypeRevoluteZ),
            sinew.Body(1., [0.5, 0., 0.], [0.01, 0.05, 0.05]), "c"),
        "unknown_body_point": lambda: sinew.CalcBodyToBaseCoordinates(arm(), zeros, 7, [0., 0., 0.]),
        "unbound_constraint_set": lambda: unbound_solve(arm()),
        "sparse_multiply_without_x": lambda: sinew.SparseMultiplyHx(arm(), np.eye(2)),
    }
    if sinew.HAS_URDFREADER:
        calls["urdf_missing_file"] = lambda: sinew.load_urdf("/nonexistent/sinew/model.urdf")
        calls["urdf_malformed"] = lambda: sinew.load_urdf_string('<robot name="r"><link name="a"></robot>')
    if sinew.HAS_MUSCLE:
        subject = sinew.SubjectInformation(sinew.GenderSet.Male, sinew.AgeGroupSet.Young18To25, 1.72, 81.7)
        calls["muscle_sign"] = lambda: sinew.Millard2016TorqueMuscle(
            sinew.DataSet.Gymnast, subject, sinew.Gymnast.HipExtension, 0., 2., 1., "hip")
    return calls


def unbound_solve(model):
    cs = sinew.ConstraintSet()
    cs.AddContactConstraint(2, [1., 0., 0.], [0., 1., 0.], "tip")
    q = np.zeros(2)
    sinew.ForwardDynamicsConstraintsDirect(model, q, q, q, cs, np.zeros(2))


@pytest.mark.parametrize("case", sorted(messages()))
def test_library_errors_keep_their_cpp_message(case, reference):
    expected = reference["errors"][case]
    assert expected != "no exception"
    with pytest.raises(sinew.RBDLError) as error:
        messages()[case]()
    assert str(error.value) == expected


def test_error_classes_of_library_errors():
    arm = two_link_arm()
    with pytest.raises(sinew.RBDLSizeMismatchError, match="argument QDot has size 1, expected 2"):
        sinew.forward_dynamics(arm, np.zeros(2), np.zeros(1), np.zeros(2))
    with pytest.raises(sinew.RBDLInvalidParameterError, match=r"argument Q\[1\] is inf, expected a finite number"):
        sinew.forward_dynamics(arm, np.array([0., math.inf]), np.zeros(2), np.zeros(2))
    floating = sinew.Model()
    floating.AddBody(0, sinew.SpatialTransform(), sinew.Joint(sinew.JointTypeFloatingBase),
                     sinew.Body(1., [0., 0., 0.], np.eye(3)), "base")
    q = np.zeros(floating.q_size)
    q[floating.q_size - 1] = 0.5  # w of the base's quaternion
    with pytest.raises(sinew.RBDLInvalidParameterError, match="quaternion.*norm 0.5"):
        sinew.forward_dynamics(floating, q, np.zeros(6), np.zeros(6))
    # As in RBDL, the exactly all-zero quaternion reads as the identity.
    sinew.forward_dynamics(floating, np.zeros(floating.q_size), np.zeros(6), np.zeros(6))


def test_wrong_dtypes_raise_type_error():
    arm = two_link_arm()
    zeros = np.zeros(2)
    with pytest.raises(TypeError, match=r"forward_dynamics: argument q must hold real numbers \(float64\), "
                                        r"got dtype complex128"):
        sinew.forward_dynamics(arm, zeros + 0j, zeros, zeros)
    with pytest.raises(TypeError, match="argument qdot must hold real numbers"):
        sinew.forward_dynamics(arm, zeros, ["a", "b"], zeros)
    with pytest.raises(TypeError, match="argument tau is None"):
        sinew.forward_dynamics(arm, zeros, zeros, None)
    with pytest.raises(TypeError, match="argument q must hold real numbers"):
        sinew.forward_dynamics(arm, np.array([True, False]), zeros, zeros)
    with pytest.raises(TypeError, match="not an array of real numbers|must hold real numbers"):
        sinew.forward_dynamics(arm, [[0.], [0., 1.]], zeros, zeros)
    with pytest.raises(TypeError):  # pybind11's own check of bound classes
        sinew.forward_dynamics("model", zeros, zeros, zeros)


def test_wrong_shapes_raise_value_error_with_the_expected_shape():
    arm = two_link_arm()
    zeros = np.zeros(2)
    with pytest.raises(sinew.RBDLSizeMismatchError, match=r"argument q has shape \(2, 1\), expected \(n,\)"):
        sinew.forward_dynamics(arm, zeros.reshape(2, 1), zeros, zeros)
    with pytest.raises(ValueError, match=r"argument body_point_position has shape \(4,\), expected \(3,\)"):
        sinew.calc_body_to_base_coordinates(arm, zeros, 1, np.zeros(4))
    with pytest.raises(ValueError, match=r"SpatialTransform: argument E has shape \(2, 2\), expected \(3, 3\)"):
        sinew.SpatialTransform(np.eye(2), np.zeros(3))
    with pytest.raises(ValueError, match=r"argument f_ext has shape \(3, 5\), expected \(k, 6\)"):
        sinew.inverse_dynamics(arm, zeros, zeros, zeros, np.zeros((3, 5)))
    with pytest.raises(ValueError, match="f_ext"):
        sinew.inverse_dynamics(arm, zeros, zeros, zeros, np.zeros((2, 6)))
    with pytest.raises(ValueError, match=r"Model.gravity: argument value has shape \(2,\)"):
        arm.gravity = [0., 1.]


def test_output_arrays_must_be_writable_contiguous_float64():
    arm = two_link_arm()
    zeros = np.zeros(2)
    with pytest.raises(sinew.RBDLSizeMismatchError,
                       match=r"ForwardDynamics: argument qddot has shape \(3,\), expected \(2,\) "
                             r"\(model.qdot_size\)"):
        sinew.ForwardDynamics(arm, zeros, zeros, zeros, np.zeros(3))
    with pytest.raises(TypeError, match="must have dtype float64, got float32"):
        sinew.ForwardDynamics(arm, zeros, zeros, zeros, np.zeros(2, dtype=np.float32))
    with pytest.raises(TypeError, match="must be a numpy.ndarray of dtype float64, got list"):
        sinew.ForwardDynamics(arm, zeros, zeros, zeros, [0., 0.])
    read_only = np.zeros(2)
    read_only.flags.writeable = False
    with pytest.raises(ValueError, match="read-only"):
        sinew.ForwardDynamics(arm, zeros, zeros, zeros, read_only)
    with pytest.raises(ValueError, match="contiguous"):
        sinew.ForwardDynamics(arm, zeros, zeros, zeros, np.zeros(4)[::2])
    with pytest.raises(ValueError, match="contiguous"):
        sinew.CompositeRigidBodyAlgorithm(arm, zeros, np.zeros((4, 4))[::2, ::2])
    with pytest.raises(sinew.RBDLSizeMismatchError,
                       match=r"argument H has shape \(2, 3\), expected \(2, 2\)"):
        sinew.CompositeRigidBodyAlgorithm(arm, zeros, np.zeros((2, 3)))
    with pytest.raises(sinew.RBDLSizeMismatchError, match=r"argument G has shape \(2,\)"):
        sinew.CalcPointJacobian(arm, zeros, 1, [0., 0., 0.], np.zeros(2))
    # A failed call leaves the output untouched.
    out = np.full(2, 5.)
    with pytest.raises(sinew.RBDLError):
        sinew.ForwardDynamics(arm, zeros, np.zeros(1), zeros, out)
    assert (out == 5.).all()
