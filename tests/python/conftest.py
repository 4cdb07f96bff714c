"""Shared set-up of the Python tests of the module `sinew`.

Every public function, method and property of the module is wrapped here in a
recorder before the tests run; test_coverage.py then fails if one of them was
never called by the suite. ctest runs the suite with PYTHONPATH pointing at the
module and SINEW_MODELS_DIR / SINEW_PYTHON_REFERENCE set (see
python_bindings_stub/CMakeLists.txt).
"""

import functools
import json
import os
import pathlib
import subprocess

import pytest

try:
    import sinew
except ImportError as error:  # pragma: no cover - a set-up problem, not a test result
    raise ImportError(
        "cannot import the module sinew: build the target sinew_python and run the tests with "
        "PYTHONPATH=<build>/python /usr/bin/python3 -m pytest tests/python (ctest does this)"
    ) from error

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent.parent

# Special methods the module defines itself (the others come from pybind11 or Python).
OWN_SPECIAL_METHODS = {"__init__", "__repr__", "__mul__", "__add__", "__len__", "__getitem__",
                       "__setitem__", "__array__"}

CALLED = set()
BOUND = {}


def _is_enum(cls):
    return hasattr(cls, "__members__")


def _recorder(name, function):
    @functools.wraps(function)
    def recorder(*args, **kwargs):
        CALLED.add(name)
        return function(*args, **kwargs)

    return recorder


def _install_recorders():
    for name, value in list(vars(sinew).items()):
        if name.startswith("_"):
            continue
        if type(value).__name__ == "builtin_function_or_method":
            BOUND[name] = "function"
            setattr(sinew, name, _recorder(name, value))
        elif isinstance(value, type) and not issubclass(value, BaseException) and not _is_enum(value):
            _install_class_recorders(value)


def _install_class_recorders(cls):
    for attribute, value in list(vars(cls).items()):
        if attribute.startswith("_") and attribute not in OWN_SPECIAL_METHODS:
            continue
        qualified = cls.__name__ + "." + attribute
        if isinstance(value, staticmethod):
            BOUND[qualified] = "static method"
            setattr(cls, attribute, staticmethod(_recorder(qualified, value.__func__)))
        elif isinstance(value, property):
            BOUND[qualified] = "property read"
            fset = None
            if value.fset is not None:
                BOUND[qualified + "="] = "property write"
                fset = _recorder(qualified + "=", value.fset)
            setattr(cls, attribute, property(_recorder(qualified, value.fget), fset, None,
                                             value.__doc__))
        elif type(value).__name__ == "instancemethod":
            BOUND[qualified] = "method"
            setattr(cls, attribute, _recorder(qualified, value))


_install_recorders()


def pytest_collection_modifyitems(config, items):
    """The coverage check runs last, and only when the whole suite was collected."""
    last = [item for item in items if item.name == "test_every_bound_function_was_called"]
    for item in last:
        items.remove(item)
        items.append(item)
    collected = {pathlib.Path(str(item.fspath)).name for item in items}
    expected = {path.name for path in HERE.glob("test_*.py")}
    if config.option.keyword or config.option.markexpr or not expected <= collected:
        for item in last:
            item.add_marker(pytest.mark.skip(reason="the coverage check needs the whole suite"))


MODELS_DIR = pathlib.Path(os.environ.get("SINEW_MODELS_DIR", REPO / "data" / "models"))


@pytest.fixture(scope="session")
def models_dir():
    """The URDF models of the repository (data/models, or $SINEW_MODELS_DIR)."""
    # They ship with the repository: a missing model is a failure, not a skip.
    if not (MODELS_DIR / "planar_human12.urdf").is_file():
        pytest.fail("the URDF models are missing: expected them in " + str(MODELS_DIR))
    return MODELS_DIR


@pytest.fixture(scope="session")
def reference():
    """What the C++ library computes (tests/python/reference_values.cc): results on the shared
    models that exist, and the messages of some errors."""
    program = os.environ.get("SINEW_PYTHON_REFERENCE")
    if not program:
        pytest.skip("SINEW_PYTHON_REFERENCE is not set (ctest sets it to the sinew-python-reference "
                    "program)")
    output = subprocess.run([program, str(MODELS_DIR)], check=True, capture_output=True, text=True)
    return json.loads(output.stdout)
