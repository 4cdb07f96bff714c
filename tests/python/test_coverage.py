"""Every public function, method and property of the module is called by the suite.

conftest.py wraps each of them in a recorder before the tests run and moves this test to the
end of the session; it is skipped when only part of the suite runs."""

import conftest
import sinew


def test_the_recorders_cover_the_module():
    # A sanity check of the introspection itself: functions, methods and properties of each kind.
    for name in ("forward_dynamics", "ForwardDynamics", "Model.AddBody", "Model.q_size",
                 "Model.gravity=", "Quaternion.fromAxisAngle", "ConstraintSet.Bind",
                 "SpatialTransform.__mul__"):
        assert name in conftest.BOUND, name
    assert len(conftest.BOUND) > 400


def test_every_bound_function_was_called():
    missing = sorted(set(conftest.BOUND) - conftest.CALLED)
    assert not missing, "%d of %d bound callables were never called by the tests:\n  %s" % (
        len(missing), len(conftest.BOUND), "\n  ".join(missing))
    assert sinew.__version__
