"""The URDF reader: both calling forms, model information, partial models, warnings, errors."""

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

import sinew

pytestmark = pytest.mark.skipif(not sinew.HAS_URDFREADER, reason="built without the URDF reader")

ARM = """<?xml version="1.0"?>
<robot name="arm">
  <link name="base">
    <inertial><origin xyz="0 0 0.05"/><mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="upper">
    <inertial><origin xyz="0 0 0.25"/><mass value="1.5"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.002"/></inertial>
  </link>
  <link name="lower">
    <inertial><origin xyz="0 0 0.15"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.001"/></inertial>
  </link>
  <link name="tool">
    <inertial><origin xyz="0 0 0.02"/><mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/><origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1.5" effort="20" velocity="3"/><dynamics damping="0.1" friction="0.2"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="upper"/><child link="lower"/><origin xyz="0 0 0.5"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.2" effort="100" velocity="0.5"/>
  </joint>
  <joint name="mount" type="fixed">
    <parent link="lower"/><child link="tool"/><origin xyz="0 0 0.3"/>
  </joint>
</robot>
"""


@pytest.fixture
def arm_file(tmp_path):
    path = tmp_path / "arm.urdf"
    path.write_text(ARM)
    return path


def check_arm(model):
    assert (model.q_size, model.qdot_size) == (2, 2)
    assert_array_equal(model.gravity, [0., 0., -9.81])
    upper, lower, tool = (model.GetBodyId(name) for name in ("upper", "lower", "tool"))
    assert model.mJoints[upper].mJointType == sinew.JointTypeRevoluteY
    assert model.mJoints[lower].mJointType == sinew.JointTypePrismatic
    assert model.IsFixedBodyId(tool)
    assert_allclose(model.GetJointFrame(lower).r, [0., 0., 0.5])
    # The tool is merged into the lower link; the base is welded to the ground (body 0),
    # whose mass the centre of mass leaves out: 1.5 + 1 + 0.2 kg.
    assert_allclose(model.mBodies[lower].mMass, 1.2)
    assert_allclose(sinew.calc_center_of_mass(model, np.zeros(2), np.zeros(2)).mass, 2.7)


def test_both_forms_read_the_same_model(arm_file):
    check_arm(sinew.load_urdf_string(ARM))
    check_arm(sinew.load_urdf(str(arm_file)))
    check_arm(sinew.load_urdf(arm_file))  # os.PathLike
    model = sinew.Model()
    assert sinew.URDFReadFromFile(str(arm_file), model, False)
    check_arm(model)
    model = sinew.Model()
    assert sinew.URDFReadFromString(ARM, model, False, False)
    check_arm(model)
    floating = sinew.load_urdf(arm_file, floating_base=True)
    assert (floating.q_size, floating.qdot_size) == (9, 8)
    assert floating.mJoints[1].mJointType == sinew.JointTypeTranslationXYZ


def test_model_info(arm_file):
    model, info = sinew.load_urdf_with_info(arm_file)
    check_arm(model)
    assert info.robot_name == "arm"
    names = [joint.name for joint in info.joints]
    assert names == ["shoulder", "slide", "mount"]
    shoulder = info.joints[0]
    assert (shoulder.type, shoulder.parent_link, shoulder.child_link) == ("revolute", "base", "upper")
    assert shoulder.body_id == model.GetBodyId("upper")
    assert (shoulder.q_index, shoulder.dof_count, shoulder.has_limits) == (0, 1, True)
    assert (shoulder.lower, shoulder.upper) == (-1., 1.5)
    assert (shoulder.velocity_limit, shoulder.effort_limit) == (3., 20.)
    assert (shoulder.damping, shoulder.friction) == (0.1, 0.2)
    assert not shoulder.is_mimic and shoulder.mimic_joint == ""
    assert (shoulder.mimic_multiplier, shoulder.mimic_offset) == (1., 0.)
    assert "URDFJointInfo(name='shoulder'" in repr(shoulder)
    limits = info.limits
    assert sorted(limits) == [0, 1]
    slide = limits[1]
    assert slide.joint_name == "slide"
    assert (slide.lower, slide.upper, slide.velocity, slide.effort) == (0., 0.2, 0.5, 100.)
    assert info.warnings == []
    # RBDL-style calls fill a given URDFModelInfo.
    given = sinew.URDFModelInfo()
    other = sinew.Model()
    sinew.URDFReadFromFile(arm_file, other, False, False, given)
    assert given.robot_name == "arm" and len(given.joints) == 3
    from_string = sinew.URDFModelInfo()
    sinew.URDFReadFromString(ARM, sinew.Model(), False, False, from_string, sinew.URDFReadOptions())
    assert from_string.limits[0].joint_name == "shoulder"
    assert sinew.URDFJointInfo().name == "" and sinew.JointLimits().joint_name == ""


def test_partial_models(arm_file):
    model = sinew.Model()
    assert sinew.PartialURDFReadFromString(ARM, model, "upper", ["lower"], False)
    assert model.q_size == 1 and model.GetBodyId("lower") != np.iinfo(np.uint32).max
    info = sinew.URDFModelInfo()
    sinew.PartialURDFReadFromString(ARM, sinew.Model(), "base", ["upper"], False, False, info)
    assert [joint.name for joint in info.joints] == ["shoulder"]
    model = sinew.Model()
    assert sinew.PartialURDFReadFromFile(arm_file, model, "base", ["upper"], False)
    assert model.q_size == 1
    assert sinew.load_partial_urdf(arm_file, "upper").q_size == 1
    assert sinew.load_partial_urdf(arm_file, "base", ["lower"], True).qdot_size == 8


def test_warnings_and_options(tmp_path):
    skewed = ARM.replace('<axis xyz="0 1 0"/>', '<axis xyz="0 2 0"/>')
    received = []
    sinew.SetURDFWarningHandler(received.append)
    try:
        model, info = sinew.Model(), sinew.URDFModelInfo()
        sinew.URDFReadFromString(skewed, model, False, False, info)
        assert info.warnings and received == info.warnings
        assert "shoulder" in received[0]
        sinew.SetURDFWarningHandler(None)
        received.clear()
        sinew.load_urdf_string(skewed)
        assert received == []
    finally:
        sinew.SetURDFWarningHandler(None)
    with pytest.raises(TypeError, match="callable"):
        sinew.SetURDFWarningHandler(42)
    # Inertias that violate the triangle inequality: a warning, or an error on request.
    impossible = ARM.replace('ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.002"',
                             'ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.05"')
    path = tmp_path / "impossible.urdf"
    path.write_text(impossible)
    model, info = sinew.load_urdf_with_info(path)
    assert any("triangle" in warning for warning in info.warnings)
    options = sinew.URDFReadOptions(reject_triangle_inequality=True)
    assert options.reject_triangle_inequality
    options.reject_triangle_inequality = False
    sinew.URDFReadFromString(impossible, sinew.Model(), False, False, None, options)
    options.reject_triangle_inequality = True
    with pytest.raises(sinew.RBDLFileParseError, match="upper"):
        sinew.URDFReadFromString(impossible, sinew.Model(), False, False, None, options)
    with pytest.raises(sinew.RBDLFileParseError):
        sinew.load_urdf_with_info(path, reject_triangle_inequality=True)


def test_read_errors(tmp_path):
    missing = tmp_path / "missing.urdf"
    with pytest.raises(sinew.RBDLInvalidFileError, match="missing.urdf") as error:
        sinew.load_urdf(missing)
    assert isinstance(error.value, OSError) and isinstance(error.value, sinew.RBDLError)
    model = sinew.Model()
    with pytest.raises(OSError):
        sinew.URDFReadFromFile(str(missing), model, False)
    with pytest.raises(sinew.RBDLFileParseError, match="line") as error:
        sinew.load_urdf_string("<robot name='r'><link name='a'></robot>")
    assert isinstance(error.value, ValueError)
    with pytest.raises(sinew.RBDLFileParseError, match="nowhere"):
        sinew.load_urdf_string(ARM.replace('<parent link="upper"/>', '<parent link="nowhere"/>'))
    # A failed read leaves the model empty.
    model = sinew.Model()
    with pytest.raises(sinew.RBDLFileParseError):
        sinew.URDFReadFromString(ARM.replace('value="1.5"', 'value="-1.5"'), model, False)
    assert model.q_size == 0 and len(model.mBodies) == 1


def test_shared_models(models_dir):
    human = sinew.load_urdf(models_dir / "planar_human12.urdf")
    assert (human.q_size, human.qdot_size) == (12, 12)
    solo = sinew.load_urdf(models_dir / "solo12.urdf", floating_base=True)
    assert (solo.q_size, solo.qdot_size) == (19, 18)
    sinew.SetURDFWarningHandler(None)
    anymal, info = sinew.load_urdf_with_info(models_dir / "anymal_c.urdf", floating_base=True)
    assert (anymal.q_size, anymal.qdot_size) == (19, 18)
    assert len(anymal.mFixedBodies) == 65
    assert info.warnings
    panda, info = sinew.load_urdf_with_info(models_dir / "panda.urdf")
    assert panda.q_size == 9 and sum(joint.is_mimic for joint in info.joints) == 1
