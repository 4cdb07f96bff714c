"""Millard 2016 torque muscles, their curves, the curve factory and the Bezier toolkit."""

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

import sinew

pytestmark = pytest.mark.skipif(not sinew.HAS_MUSCLE, reason="built without the muscle add-on")


def young_male():
    return sinew.SubjectInformation(sinew.GenderSet.Male, sinew.AgeGroupSet.Young18To25, 1.72, 81.7)


def hip(angle_sign=-1.):
    return sinew.Millard2016TorqueMuscle(sinew.DataSet.Gymnast, young_male(), sinew.Gymnast.HipExtension,
                                         0., angle_sign, 1., "hip ext")


def test_subject_and_enums():
    subject = sinew.SubjectInformation()
    subject.gender = sinew.GenderSet.Female
    subject.ageGroup = sinew.AgeGroupSet.SeniorOver65
    subject.heightInMeters = 1.6
    subject.massInKg = 60.
    assert (subject.gender, subject.ageGroup) == (sinew.GenderSet.Female, sinew.AgeGroupSet.SeniorOver65)
    assert (subject.heightInMeters, subject.massInKg) == (1.6, 60.)
    assert sinew.DataSet.names == ["Anderson2007", "Gymnast"]
    assert sinew.JointTorqueSet.names[int(sinew.JointTorqueSet.LumbarFlexion)] == "LumbarFlexion"
    assert int(sinew.Gymnast.HipExtension) == int(sinew.JointTorqueSet.HipExtension)
    assert len(sinew.Anderson2007.names) == 6


def test_torque_and_its_derivatives():
    muscle = hip()
    angle, velocity, activation = 0.4, -0.7, 0.6
    torque = muscle.calcJointTorque(angle, velocity, activation)
    info = muscle.calcTorqueMuscleInfo(angle, velocity, activation)
    assert_allclose(info.jointTorque, torque, rtol=1e-14)
    same = sinew.TorqueMuscleInfo()
    assert muscle.calcTorqueMuscleInfo(angle, velocity, activation, same) is same
    assert same.jointTorque == info.jointTorque
    h = 1e-6
    d_angle = (muscle.calcJointTorque(angle + h, velocity, activation) -
               muscle.calcJointTorque(angle - h, velocity, activation)) / (2. * h)
    d_velocity = (muscle.calcJointTorque(angle, velocity + h, activation) -
                  muscle.calcJointTorque(angle, velocity - h, activation)) / (2. * h)
    d_activation = (muscle.calcJointTorque(angle, velocity, activation + h) -
                    muscle.calcJointTorque(angle, velocity, activation - h)) / (2. * h)
    assert_allclose(info.DjointTorque_DjointAngle, d_angle, rtol=1e-6)
    assert_allclose(info.DjointTorque_DjointAngularVelocity, d_velocity, rtol=1e-6)
    assert_allclose(info.DjointTorque_Dactivation, d_activation, rtol=1e-6)
    # calcActivation inverts calcJointTorque.
    summary = muscle.calcActivation(angle, velocity, torque)
    assert_allclose(summary.activation, activation, rtol=1e-12)
    assert_allclose(summary.jointTorque, torque, rtol=1e-12)
    given = sinew.TorqueMuscleSummary()
    assert muscle.calcActivation(angle, velocity, torque, given) is given
    assert_allclose(given.fiberTorque * muscle.getJointTorqueSign(), torque, rtol=1e-12)
    assert_allclose(muscle.calcMaximumActiveIsometricTorqueScalingFactor(angle, velocity, activation,
                                                                         2. * torque), 2., rtol=1e-12)
    # The curves of the muscle are the ones the info reports.
    t_a = muscle.getActiveTorqueAngleCurve().calcValue(info.fiberAngle)
    t_p = muscle.getPassiveTorqueAngleCurve().calcValue(info.fiberAngle)
    w = info.fiberAngularVelocity / muscle.getMaximumConcentricJointAngularVelocity()
    t_v = muscle.getTorqueAngularVelocityCurve().calcValue(w * muscle.getJointTorqueSign())
    assert_allclose(t_a, info.fiberActiveTorqueAngleMultiplier, rtol=1e-12)
    assert_allclose(t_p, info.fiberPassiveTorqueAngleMultiplier, rtol=1e-12)
    assert_allclose(t_v, info.fiberTorqueAngularVelocityMultiplier, rtol=1e-12)


def test_info_and_summary_fields_are_writable():
    for struct in (sinew.TorqueMuscleInfo(), sinew.TorqueMuscleSummary(),
                   sinew.TorqueMuscleParameterFittingData()):
        for name, value in type(struct).__dict__.items():
            if not isinstance(value, property) or value.fset is None:
                continue
            current = getattr(struct, name)
            new = (not current) if isinstance(current, bool) else (
                7 if isinstance(current, int) else 0.25)
            setattr(struct, name, new)
            assert getattr(struct, name) == new, name
    assert sinew.TorqueMuscleInfo().fittingInfo.ndim == 1
    assert sinew.TorqueMuscleParameterFittingData().summaryDataAtMinimumActivation.shape == (9,)


def test_accessors():
    muscle = hip()
    assert muscle.getName() == "hip ext"
    muscle.setName("renamed")
    assert muscle.getName() == "renamed" and "renamed" in repr(muscle)
    assert muscle.getDataSet() == sinew.DataSet.Gymnast
    assert muscle.getGender() == sinew.GenderSet.Male
    assert muscle.getAgeGroup() == sinew.AgeGroupSet.Young18To25
    assert muscle.getJointTorque() == sinew.JointTorqueSet.HipExtension
    assert (muscle.getSubjectMass(), muscle.getSubjectHeight()) == (81.7, 1.72)
    assert (muscle.getJointTorqueSign(), muscle.getJointAngleSign()) == (1., -1.)
    assert muscle.getJointAngleOffset() == 0.
    assert muscle.getMaximumActiveIsometricTorque() > 0.
    assert muscle.getActiveTorqueAngleCurveWidth() > 0.
    for getter in ("getJointAngleAtMaximumActiveIsometricTorque",
                   "getJointAngleAtOneNormalizedPassiveIsometricTorque",
                   "getJointAngleAtSmallestNormalizedPassiveIsometricTorque"):
        assert math.isfinite(getattr(muscle, getter)()), getter
    # Setters round trip through their getters.
    for name, value in (("MaximumActiveIsometricTorque", 250.), ("MaximumConcentricJointAngularVelocity", 9.),
                        ("PassiveTorqueScale", 0.5), ("PassiveCurveAngleOffset", 0.1),
                        ("NormalizedDampingCoefficient", 0.2), ("TorqueVelocityMultiplierAtHalfOmegaMax", 0.25),
                        ("ActiveTorqueAngleCurveBlendingVariable", 0.3),
                        ("PassiveTorqueAngleCurveBlendingVariable", 0.4),
                        ("TorqueAngularVelocityCurveBlendingVariable", 0.1),
                        ("ActiveTorqueAngleCurveAngleScaling", 1.2)):
        getattr(muscle, "set" + name)(value)
        assert_allclose(getattr(muscle, "get" + name)(), value, err_msg=name)
    with pytest.raises(sinew.RBDLInvalidParameterError):
        muscle.setActiveTorqueAngleCurveBlendingVariable(1.5)


def test_passive_fitting_and_profiles(tmp_path):
    muscle = hip()
    angle = muscle.getJointAngleAtOneNormalizedPassiveIsometricTorque()
    target = 0.3 * muscle.getMaximumActiveIsometricTorque()
    muscle.fitPassiveTorqueScale(angle, target)
    assert_allclose(muscle.calcTorqueMuscleInfo(angle, 0., 0.).fiberPassiveTorque, target, rtol=1e-8)
    other = hip()
    other.fitPassiveCurveAngleOffset(angle, target)
    assert_allclose(other.calcTorqueMuscleInfo(angle, 0., 0.).fiberPassiveTorque, target, rtol=1e-6)
    muscle.printJointTorqueProfileToFile(str(tmp_path), "hip", 20)
    assert sorted(p.suffix for p in tmp_path.iterdir()) == [".csv", ".csv"]


@pytest.mark.skipif(not hasattr(sinew, "TorqueMuscleFittingToolkit"), reason="built without NLopt")
def test_fitting_makes_a_too_strong_profile_feasible():
    muscle = hip(1.)
    n = 40
    q = 0.2 + 1.6 * np.arange(n) / (n - 1)
    qd = 6. * np.sin(0.3 * np.arange(n))
    tau = 1.6 * np.array([muscle.calcJointTorque(q[j], qd[j], 1.) for j in range(n)])
    assert max(muscle.calcActivation(q[j], qd[j], tau[j]).activation for j in range(n)) > 1.
    fit = sinew.TorqueMuscleFittingToolkit.fitTorqueMuscleParameters(muscle, q, qd, tau, 1., 3.)
    assert fit.fittingConverged and fit.isTorqueMuscleActive
    given = sinew.TorqueMuscleParameterFittingData()
    assert sinew.TorqueMuscleFittingToolkit.fitTorqueMuscleParameters(
        muscle, q, qd, tau, 1., 3., given) is given
    fitted = hip(1.)
    fitted.setFittedParameters(fit)
    assert max(fitted.calcActivation(q[j], qd[j], tau[j]).activation for j in range(n)) <= 1. + 1e-6
    with pytest.raises(sinew.RBDLSizeMismatchError):
        sinew.TorqueMuscleFittingToolkit.fitTorqueMuscleParameters(muscle, q, qd[:3], tau, 1., 3.)


def test_curve_factory():
    F = sinew.TorqueMuscleFunctionFactory
    gauss = F.createGaussianShapedActiveTorqueAngleCurve(1., 0.5, "gauss")
    assert_allclose(gauss.calcValue(1.), 1., rtol=1e-12)
    assert_allclose(gauss.calcValue(1.5), math.exp(-0.5), rtol=2e-2)
    detailed = F.createGaussianShapedActiveTorqueAngleCurve(1., 0.5, 0.1, 0.05, 0.5, "gauss2")
    assert_allclose(detailed.calcValue(1.), 1., rtol=1e-12)
    tv = F.createTorqueVelocityCurve(1.3, 0.3, "tv")
    assert_allclose([tv.calcValue(-1.), tv.calcValue(0.), tv.calcValue(1.)], [1.3, 1., 0.], atol=1e-10)
    assert_allclose(tv.calcValue(0.5), 0.3, atol=1e-3)  # the Bezier fit passes near this point
    # The short form uses the slopes (0, -0.025, 0) and the eccentric curviness 0.75.
    tv2 = F.createTorqueVelocityCurve(1.3, 0.3, 0., -0.025, 0., 0.75, "tv2")
    w = np.linspace(-1.2, 1.2, 25)
    assert_allclose(tv2.calcValue(w), tv.calcValue(w), rtol=1e-14)
    passive = F.createPassiveTorqueAngleCurve(0.2, 1.2, "passive")
    assert_allclose([passive.calcValue(0.2), passive.calcValue(1.2)], [0., 1.], atol=1e-10)
    assert passive.calcValue(0.) == 0.
    passive2 = F.createPassiveTorqueAngleCurve(0.2, 1.2, 0.1, 3., 0.5, "passive2")
    assert_allclose(passive2.calcValue(1.2), 1., atol=1e-10)
    tendon = F.createTendonTorqueAngleCurve(0.05, "tendon")
    assert_allclose([tendon.calcValue(0.), tendon.calcValue(0.05)], [0., 1.], atol=1e-10)
    tendon2 = F.createTendonTorqueAngleCurve(0.05, 40., 0.6, 0.5, "tendon2")
    assert_allclose(tendon2.calcValue(0.05), 1., atol=1e-10)
    blend = F.createDampingBlendingCurve(0.1, "blend")
    assert_allclose([blend.calcValue(-1.), blend.calcValue(1.)], [0., 1.], atol=1e-10)
    # Anderson 2007 hip extension coefficients (RBDL's table): peak 1 at c3.
    active = F.createAnderson2007ActiveTorqueAngleCurve(0.6, 1.5, "and_active")
    assert_allclose(active.calcValue(1.5), 1., rtol=1e-9)
    velocity = F.createAnderson2007ActiveTorqueVelocityCurve(0.8, 0.9, 0.85, 1.1, 1.6, "and_tv")
    assert_allclose(velocity.calcValue(0.), 1., rtol=1e-9)
    anderson_passive = F.createAnderson2007PassiveTorqueAngleCurve(200., 0.5, -0.02, -8., 0.02, 3.,
                                                                   "and_passive")
    assert anderson_passive.getName() == "and_passive"
    # The RBDL form updates the curve it is given.
    curve = sinew.SmoothSegmentedFunction()
    assert F.createTendonTorqueAngleCurve(0.05, "updated", curve) is curve
    assert curve.getName() == "updated"


def test_smooth_segmented_function_and_toolkit(tmp_path):
    T = sinew.SegmentedQuinticBezierToolkit
    curviness = T.scaleCurviness(0.5)
    assert curviness == pytest.approx(0.5)
    corner = T.calcQuinticBezierCornerControlPoints(0., 0., 0., 1., 1., 2., curviness)
    assert corner.shape == (6, 2)
    xs, ys = corner[:, 0], corner[:, 1]
    u = T.calcU(0.4, xs, 1e-12, 50)
    assert_allclose(T.calcQuinticBezierCurveVal(u, xs), 0.4, atol=1e-12)
    h = 1e-6
    du = (T.calcQuinticBezierCurveVal(u + h, ys) - T.calcQuinticBezierCurveVal(u - h, ys)) / (2. * h)
    assert_allclose(T.calcQuinticBezierCurveDerivU(u, ys, 1), du, rtol=1e-7)
    dydx = T.calcQuinticBezierCurveDerivU(u, ys, 1) / T.calcQuinticBezierCurveDerivU(u, xs, 1)
    assert_allclose(T.calcQuinticBezierCurveDerivDYDX(u, xs, ys, 1), dydx, rtol=1e-12)
    assert T.calcIndex(0.4, xs.reshape(6, 1)) == 0
    curve = sinew.SmoothSegmentedFunction(xs.reshape(6, 1), ys.reshape(6, 1), 0., 1., 0., 1., 0., 2.,
                                          "corner")
    assert curve.getName() == "corner" and "corner" in repr(curve)
    assert_allclose(curve.getCurveDomain(), [0., 1.])
    assert_allclose(curve.calcValue(0.4), T.calcQuinticBezierCurveVal(u, ys), atol=1e-10)
    # Linear extrapolation outside the domain, element-wise evaluation of arrays.
    assert_allclose(curve.calcValue(2.), 1. + 2. * 1., atol=1e-12)
    values = curve.calcValue(np.array([[0., 0.4], [1., 2.]]))
    assert values.shape == (2, 2)
    assert_allclose(values[0, 1], curve.calcValue(0.4))
    assert_allclose(curve.calcDerivative(0.4, 1), dydx, rtol=1e-9)
    assert_allclose(curve.calcDerivative([0.4], 0), [curve.calcValue(0.4)])
    assert_allclose(curve.calcInverseValue(curve.calcValue(0.4), 0.5), 0.4, atol=1e-9)
    sampled = curve.calcSampledCurve(2, 0., 1.)
    assert sampled.shape[1] == 4
    assert_allclose(curve.getXControlPoints(), xs.reshape(1, 6))
    assert_allclose(curve.getYControlPoints(), ys.reshape(1, 6))
    assert curve.getArgumentSize() == 1 and curve.getMaxDerivativeOrder() == 6
    curve.printCurveToCSVFile(str(tmp_path), "corner", 0., 1.)
    assert (tmp_path / "corner.csv").is_file()
    shifted = sinew.SmoothSegmentedFunction(xs.reshape(6, 1), ys.reshape(6, 1), 0., 1., 0., 1., 0., 2.,
                                            "shifted")
    shifted.shift(1., 2.)
    assert_allclose(shifted.calcValue(1.4), curve.calcValue(0.4) + 2., atol=1e-10)
    shifted.scale(2., 3.)
    assert_allclose(shifted.getCurveDomain(), [2., 4.])
    shifted.setName("renamed")
    assert shifted.getName() == "renamed"
    shifted.updSmoothSegmentedFunction(xs.reshape(6, 1), ys.reshape(6, 1), 0., 1., 0., 1., 0., 2.,
                                       "again")
    assert_allclose(shifted.calcValue(0.4), curve.calcValue(0.4))
    with pytest.raises(sinew.RBDLError):
        sinew.SmoothSegmentedFunction().calcValue(0.)
    with pytest.raises(TypeError):
        curve.calcValue("x")
    with pytest.raises(sinew.RBDLInvalidParameterError):
        T.calcQuinticBezierCurveVal(0.5, xs[:4])
