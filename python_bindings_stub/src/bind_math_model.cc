// Spatial algebra, quaternions, math utilities, Body, Joint and Model.
#include "bindings.h"

#include <limits>
#include <sstream>

namespace sinew_python {

using rbd::Body;
using rbd::FixedBody;
using rbd::Joint;
using rbd::JointType;
using rbd::Model;
using rmath::Matrix3d;
using rmath::MatrixNd;
using rmath::Quaternion;
using rmath::SpatialMatrix;
using rmath::SpatialRigidBodyInertia;
using rmath::SpatialTransform;
using rmath::SpatialVector;
using rmath::Vector3d;
using rmath::VectorNd;

namespace {

std::string formatVector(const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::ostringstream text;
  text.precision(6);
  text << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i)
    text << (i ? ", " : "") << v[i];
  text << "]";
  return text.str();
}

/// Number of dimensions of an array-like argument (for overloads on shape).
int ndimOf(const ArrayIn& in) {
  py::array array = py::array::ensure(in.object);
  if (!array) {
    PyErr_Clear();
    return -1;
  }
  return static_cast<int>(array.ndim());
}

void checkJointId(const char* function, const Model& model, unsigned int joint_id) {
  if (joint_id == 0 || joint_id >= model.mJoints.size()) {
    std::ostringstream msg;
    msg << function << ": joint id " << joint_id << " does not exist (valid: 1 to "
        << model.mJoints.size() - 1 << ")";
    throw rbd::Errors::RBDLInvalidParameterError(msg.str());
  }
}

void checkSize(const char* function, const char* argument, const VectorNd& v, unsigned int size,
               const char* size_name) {
  if (v.size() != static_cast<Eigen::Index>(size)) {
    std::ostringstream msg;
    msg << function << ": argument " << argument << " has shape (" << v.size() << ",), expected ("
        << size << ",) (" << size_name << ")";
    throw rbd::Errors::RBDLSizeMismatchError(msg.str());
  }
}

// ------------------------------------------------------------ spatial algebra

void bindSpatialAlgebra(py::module_& m) {
  py::class_<SpatialTransform> transform(
      m, "SpatialTransform",
      "Plücker coordinate transform B_X_A = (E, r) from frame A to frame B: E (3x3) rotates A "
      "coordinates into B coordinates, r (m) is the origin of B in A coordinates.");
  transform.def(py::init<>(), "The identity transform.")
      .def(py::init([](const ArrayIn& E, const ArrayIn& r) {
             return SpatialTransform(matrix3In(E, {"SpatialTransform", "E"}),
                                     vector3In(r, {"SpatialTransform", "r"}));
           }),
           py::arg("E"), py::arg("r"), "Transform from rotation E (3x3) and translation r (3, m).");
  defFixedMember(transform, "E", &SpatialTransform::E, "SpatialTransform.E",
                 "Rotation from A to B coordinates (3x3 view).");
  defFixedMember(transform, "r", &SpatialTransform::r, "SpatialTransform.r",
                 "Origin of B in A coordinates (3, m, view).");
  transform
      .def(
          "apply",
          [](const SpatialTransform& X, const SpatialRigidBodyInertia& I) { return X.apply(I); },
          py::arg("inertia"), "Inertia I given in A, expressed in B: X^* I X^-1.")
      .def(
          "apply",
          [](const SpatialTransform& X, const ArrayIn& v) {
            return toArray1(X.apply(vector6In(v, {"SpatialTransform.apply", "v"})));
          },
          py::arg("v"), "Motion vector v [angular; linear] from A to B coordinates: X v.")
      .def(
          "applyTranspose",
          [](const SpatialTransform& X, const SpatialRigidBodyInertia& I) {
            return X.applyTranspose(I);
          },
          py::arg("inertia"), "Inertia given in B, expressed in A: X^T I X.")
      .def(
          "applyTranspose",
          [](const SpatialTransform& X, const ArrayIn& f) {
            return toArray1(
                X.applyTranspose(vector6In(f, {"SpatialTransform.applyTranspose", "f"})));
          },
          py::arg("f"), "Force vector f [moment; force] from B to A coordinates: X^T f.")
      .def(
          "applyAdjoint",
          [](const SpatialTransform& X, const ArrayIn& f) {
            return toArray1(X.applyAdjoint(vector6In(f, {"SpatialTransform.applyAdjoint", "f"})));
          },
          py::arg("f"), "Force vector f from A to B coordinates: X^* f.")
      .def(
          "toMatrix", [](const SpatialTransform& X) { return toArray2(X.toMatrix()); },
          "6x6 motion transform [E 0; -E rx E].")
      .def(
          "toMatrixAdjoint",
          [](const SpatialTransform& X) { return toArray2(X.toMatrixAdjoint()); },
          "6x6 force transform [E -E rx; 0 E].")
      .def(
          "toMatrixTranspose",
          [](const SpatialTransform& X) { return toArray2(X.toMatrixTranspose()); },
          "Transpose of the 6x6 motion transform.")
      .def("inverse", &SpatialTransform::inverse, "The transform from B to A.")
      .def(
          "__mul__", [](const SpatialTransform& a, const SpatialTransform& b) { return a * b; },
          py::is_operator(), "Composition: (X1 * X2) v = X1 (X2 v).")
      .def("__repr__", [](const SpatialTransform& X) {
        return "SpatialTransform(E=" +
               formatVector(Eigen::Map<const Eigen::VectorXd>(X.E.data(), 9)) +
               " (column-major), r=" + formatVector(X.r) + ")";
      });

  py::class_<SpatialRigidBodyInertia> inertia(
      m, "SpatialRigidBodyInertia",
      "Rigid-body spatial inertia about the origin of its frame: mass m (kg), first moment h = m "
      "com (kg m) and the rotational inertia about the origin (kg m^2, lower triangle).");
  inertia.def(py::init<>())
      .def(py::init([](double mass, const ArrayIn& h, const ArrayIn& I) {
             return SpatialRigidBodyInertia(mass,
                                            vector3In(h, {"SpatialRigidBodyInertia", "com_mass"}),
                                            matrix3In(I, {"SpatialRigidBodyInertia", "inertia"}));
           }),
           py::arg("mass"), py::arg("com_mass"), py::arg("inertia"),
           "From mass (kg), h = mass * com (kg m) and the inertia about the frame origin (3x3).")
      .def(py::init([](double mass, const ArrayIn& h, double Ixx, double Iyx, double Iyy,
                       double Izx, double Izy, double Izz) {
             return SpatialRigidBodyInertia(mass,
                                            vector3In(h, {"SpatialRigidBodyInertia", "com_mass"}),
                                            Ixx, Iyx, Iyy, Izx, Izy, Izz);
           }),
           py::arg("mass"), py::arg("com_mass"), py::arg("Ixx"), py::arg("Iyx"), py::arg("Iyy"),
           py::arg("Izx"), py::arg("Izy"), py::arg("Izz"))
      .def_readwrite("m", &SpatialRigidBodyInertia::m, "Mass (kg).");
  defFixedMember(inertia, "h", &SpatialRigidBodyInertia::h, "SpatialRigidBodyInertia.h",
                 "First moment of mass m * com (kg m, view).");
  inertia.def_readwrite("Ixx", &SpatialRigidBodyInertia::Ixx)
      .def_readwrite("Iyx", &SpatialRigidBodyInertia::Iyx)
      .def_readwrite("Iyy", &SpatialRigidBodyInertia::Iyy)
      .def_readwrite("Izx", &SpatialRigidBodyInertia::Izx)
      .def_readwrite("Izy", &SpatialRigidBodyInertia::Izy)
      .def_readwrite("Izz", &SpatialRigidBodyInertia::Izz)
      .def(
          "inertia", [](const SpatialRigidBodyInertia& I) { return toArray2(I.inertia()); },
          "Rotational inertia about the frame origin (3x3, kg m^2).")
      .def(
          "toMatrix", [](const SpatialRigidBodyInertia& I) { return toArray2(I.toMatrix()); },
          "The 6x6 spatial inertia [I_O, hx; hx^T, m 1].")
      .def(
          "createFromMatrix",
          [](SpatialRigidBodyInertia& I, const ArrayIn& M) {
            I.createFromMatrix(matrix6In(M, {"SpatialRigidBodyInertia.createFromMatrix", "Ic"}));
          },
          py::arg("Ic"), "Reads m, h and the rotational inertia from a 6x6 spatial inertia.")
      .def_static(
          "createFromMassComInertiaC",
          [](double mass, const ArrayIn& com, const ArrayIn& inertia_C) {
            return SpatialRigidBodyInertia::createFromMassComInertiaC(
                mass, vector3In(com, {"SpatialRigidBodyInertia.createFromMassComInertiaC", "com"}),
                matrix3In(inertia_C,
                          {"SpatialRigidBodyInertia.createFromMassComInertiaC", "inertia_C"}));
          },
          py::arg("mass"), py::arg("com"), py::arg("inertia_C"),
          "Inertia about the frame origin from mass (kg), centre of mass (m) and the rotational "
          "inertia about the centre of mass (kg m^2).")
      .def(
          "__mul__",
          [](const SpatialRigidBodyInertia& I, const ArrayIn& v) {
            return toArray1(I * vector6In(v, {"SpatialRigidBodyInertia.__mul__", "v"}));
          },
          py::is_operator(), "Spatial momentum I v of a motion v [angular; linear].")
      .def(
          "__add__",
          [](const SpatialRigidBodyInertia& a, const SpatialRigidBodyInertia& b) { return a + b; },
          py::is_operator())
      .def("__repr__", [](const SpatialRigidBodyInertia& I) {
        std::ostringstream text;
        text << "SpatialRigidBodyInertia(m=" << I.m << ", h=" << formatVector(I.h)
             << ", Ixx=" << I.Ixx << ", Iyx=" << I.Iyx << ", Iyy=" << I.Iyy << ", Izx=" << I.Izx
             << ", Izy=" << I.Izy << ", Izz=" << I.Izz << ")";
        return text.str();
      });

  py::class_<Quaternion> quaternion(
      m, "Quaternion",
      "Unit quaternion (x, y, z, w) of a body frame's orientation in its parent; toMatrix() is "
      "the coordinate transform E (parent to body). Converts to numpy with numpy.asarray(q).");
  quaternion.def(py::init<>(), "The identity (0, 0, 0, 1).")
      .def(py::init<double, double, double, double>(), py::arg("x"), py::arg("y"), py::arg("z"),
           py::arg("w"))
      .def(py::init([](const ArrayIn& xyzw) {
             return Quaternion(vector4In(xyzw, {"Quaternion", "xyzw"}));
           }),
           py::arg("xyzw"), "From an array-like (x, y, z, w).")
      .def_static(
          "fromPythonArray",
          [](const ArrayIn& xyzw) {
            return Quaternion(vector4In(xyzw, {"Quaternion.fromPythonArray", "xyzw"}));
          },
          py::arg("xyzw"), "RBDL's name: from an array-like (x, y, z, w).")
      .def_static(
          "fromPythonMatrix",
          [](const ArrayIn& E) {
            return Quaternion::fromMatrix(matrix3In(E, {"Quaternion.fromPythonMatrix", "E"}));
          },
          py::arg("E"), "RBDL's name for fromMatrix.")
      .def_static("fromGLRotate", &Quaternion::fromGLRotate, py::arg("angle_deg"), py::arg("x"),
                  py::arg("y"), py::arg("z"),
                  "Rotation of angle_deg degrees about the axis (x, y, z), as glRotate.")
      .def_static(
          "fromAxisAngle",
          [](const ArrayIn& axis, double angle) {
            return Quaternion::fromAxisAngle(vector3In(axis, {"Quaternion.fromAxisAngle", "axis"}),
                                             angle);
          },
          py::arg("axis"), py::arg("angle_rad"), "Rotation of angle_rad about axis (normalised).")
      .def_static(
          "fromMatrix",
          [](const ArrayIn& E) {
            return Quaternion::fromMatrix(matrix3In(E, {"Quaternion.fromMatrix", "E"}));
          },
          py::arg("E"), "Quaternion of a coordinate transform E (inverse of toMatrix), w >= 0.")
      .def_static(
          "fromZYXAngles",
          [](const ArrayIn& a) {
            return Quaternion::fromZYXAngles(vector3In(a, {"Quaternion.fromZYXAngles", "zyx"}));
          },
          py::arg("zyx_angles"), "Orientation of an EulerZYX joint at q = zyx_angles (rad).")
      .def_static(
          "fromYXZAngles",
          [](const ArrayIn& a) {
            return Quaternion::fromYXZAngles(vector3In(a, {"Quaternion.fromYXZAngles", "yxz"}));
          },
          py::arg("yxz_angles"), "Orientation of an EulerYXZ joint at q = yxz_angles (rad).")
      .def_static(
          "fromXYZAngles",
          [](const ArrayIn& a) {
            return Quaternion::fromXYZAngles(vector3In(a, {"Quaternion.fromXYZAngles", "xyz"}));
          },
          py::arg("xyz_angles"), "RBDL's XYZ angles: toMatrix() = rotx(x) roty(y) rotz(z).")
      .def(
          "toMatrix", [](const Quaternion& q) { return toArray2(q.toMatrix()); },
          "Coordinate transform E (parent to body), 3x3.")
      .def("conjugate", &Quaternion::conjugate)
      .def(
          "slerp",
          [](const Quaternion& q, double alpha, py::handle other) {
            return q.slerp(alpha, quaternionIn(other, {"Quaternion.slerp", "quat"}));
          },
          py::arg("alpha"), py::arg("quat"), "Spherical interpolation: alpha = 0 gives self.")
      .def(
          "timeStep",
          [](Quaternion& q, const ArrayIn& omega, double dt) {
            return q.timeStep(vector3In(omega, {"Quaternion.timeStep", "omega"}), dt);
          },
          py::arg("omega"), py::arg("dt"),
          "Orientation after turning with angular velocity omega (rad/s, parent frame) for dt (s).")
      .def(
          "rotate",
          [](const Quaternion& q, const ArrayIn& v) {
            return toArray1(q.rotate(vector3In(v, {"Quaternion.rotate", "vec"})));
          },
          py::arg("vec"), "E vec: a parent-frame vector in body coordinates.")
      .def(
          "omegaToQDot",
          [](const Quaternion& q, const ArrayIn& omega) {
            return toArray1(q.omegaToQDot(vector3In(omega, {"Quaternion.omegaToQDot", "omega"})));
          },
          py::arg("omega"), "Quaternion rate (4,) for the body-frame angular velocity (rad/s).")
      .def(
          "__mul__", [](const Quaternion& a, const Quaternion& b) { return a * b; },
          py::is_operator(), "Hamilton product: rotation b followed by self (active view).")
      .def(
          "__mul__", [](const Quaternion& a, double s) { return a * s; }, py::is_operator())
      .def("__len__", [](const Quaternion&) { return 4; })
      .def("__getitem__",
           [](const Quaternion& q, int i) {
             if (i < -4 || i > 3) throw py::index_error("Quaternion index out of range (0 to 3)");
             return q[i < 0 ? i + 4 : i];
           })
      .def("__setitem__",
           [](Quaternion& q, int i, double value) {
             if (i < -4 || i > 3) throw py::index_error("Quaternion index out of range (0 to 3)");
             q[i < 0 ? i + 4 : i] = value;
           })
      .def(
          "toNumpy", [](const Quaternion& q) { return toArray1(q); }, "New array (x, y, z, w).")
      .def(
          "__array__",
          [](const Quaternion& q, py::object dtype, py::object) {
            py::array result = toArray1(q);
            return dtype.is_none() ? result : py::array(result.attr("astype")(dtype));
          },
          py::arg("dtype") = py::none(), py::arg("copy") = py::none(),
          "numpy.asarray(quat): a new array (x, y, z, w).")
      .def("__repr__", [](const Quaternion& q) { return "Quaternion(" + formatVector(q) + ")"; });

  m.def(
      "Xrot",
      [](double angle, const ArrayIn& axis) {
        return rmath::Xrot(angle, vector3In(axis, {"Xrot", "axis"}));
      },
      py::arg("angle_rad"), py::arg("axis"), "Coordinate rotation by angle_rad about a unit axis.");
  m.def("Xrotx", &rmath::Xrotx, py::arg("xrot"), "Coordinate rotation about x (rad).");
  m.def("Xroty", &rmath::Xroty, py::arg("yrot"), "Coordinate rotation about y (rad).");
  m.def("Xrotz", &rmath::Xrotz, py::arg("zrot"), "Coordinate rotation about z (rad).");
  m.def(
      "Xtrans",
      [](const ArrayIn& r) {
        return rmath::Xtrans(vector3In(r, {"Xtrans", "r"}));
      },
      py::arg("r"), "Translation to the origin r (m).");
  m.def(
      "crossm",
      [](const ArrayIn& v1, const ArrayIn& v2) {
        return toArray1(
            rmath::crossm(vector6In(v1, {"crossm", "v1"}), vector6In(v2, {"crossm", "v2"})));
      },
      py::arg("v1"), py::arg("v2"), "Motion cross product v1 x v2 (Featherstone 2.31).");
  m.def(
      "crossm",
      [](const ArrayIn& v) {
        return toArray2(rmath::crossm(vector6In(v, {"crossm", "v"})));
      },
      py::arg("v"), "Motion cross-product matrix v x (6x6).");
  m.def(
      "crossf",
      [](const ArrayIn& v1, const ArrayIn& v2) {
        return toArray1(
            rmath::crossf(vector6In(v1, {"crossf", "v1"}), vector6In(v2, {"crossf", "v2"})));
      },
      py::arg("v1"), py::arg("v2"), "Force cross product v1 x* v2 (Featherstone 2.32).");
  m.def(
      "crossf",
      [](const ArrayIn& v) {
        return toArray2(rmath::crossf(vector6In(v, {"crossf", "v"})));
      },
      py::arg("v"), "Force cross-product matrix v x* (6x6).");
  m.def(
      "VectorCrossMatrix",
      [](const ArrayIn& v) {
        return toArray2(rmath::VectorCrossMatrix(vector3In(v, {"VectorCrossMatrix", "vector"})));
      },
      py::arg("vector"), "Skew-symmetric matrix with VectorCrossMatrix(a) b = a x b.");

  m.def(
      "rotx", [](double x) { return toArray2(rmath::rotx(x)); }, py::arg("xrot"),
      "Coordinate rotation matrix about x (rad).");
  m.def(
      "roty", [](double y) { return toArray2(rmath::roty(y)); }, py::arg("yrot"),
      "Coordinate rotation matrix about y (rad).");
  m.def(
      "rotz", [](double z) { return toArray2(rmath::rotz(z)); }, py::arg("zrot"),
      "Coordinate rotation matrix about z (rad).");
  m.def(
      "rotxdot", [](double x, double xdot) { return toArray2(rmath::rotxdot(x, xdot)); },
      py::arg("x"), py::arg("xdot"), "Time derivative of rotx(x) at rate xdot (rad/s).");
  m.def(
      "rotydot", [](double y, double ydot) { return toArray2(rmath::rotydot(y, ydot)); },
      py::arg("y"), py::arg("ydot"), "Time derivative of roty(y) at rate ydot (rad/s).");
  m.def(
      "rotzdot", [](double z, double zdot) { return toArray2(rmath::rotzdot(z, zdot)); },
      py::arg("z"), py::arg("zdot"), "Time derivative of rotz(z) at rate zdot (rad/s).");
  m.def(
      "Xtrans_mat",
      [](const ArrayIn& r) {
        return toArray2(rmath::Xtrans_mat(vector3In(r, {"Xtrans_mat", "r"})));
      },
      py::arg("displacement"), "6x6 matrix of Xtrans (m).");
  m.def(
      "Xrotx_mat", [](double x) { return toArray2(rmath::Xrotx_mat(x)); }, py::arg("xrot"));
  m.def(
      "Xroty_mat", [](double y) { return toArray2(rmath::Xroty_mat(y)); }, py::arg("yrot"));
  m.def(
      "Xrotz_mat", [](double z) { return toArray2(rmath::Xrotz_mat(z)); }, py::arg("zrot"));
  m.def(
      "XtransRotZYXEuler",
      [](const ArrayIn& d, const ArrayIn& zyx) {
        return toArray2(
            rmath::XtransRotZYXEuler(vector3In(d, {"XtransRotZYXEuler", "displacement"}),
                                     vector3In(zyx, {"XtransRotZYXEuler", "zyx_euler"})));
      },
      py::arg("displacement"), py::arg("zyx_euler"),
      "Xrotz(z) Xroty(y) Xrotx(x) Xtrans(d) as a 6x6 matrix, zyx_euler = (z, y, x) in rad.");
  m.def(
      "parallel_axis",
      [](const ArrayIn& inertia, double mass, const ArrayIn& com) {
        return toArray2(rmath::parallel_axis(matrix3In(inertia, {"parallel_axis", "inertia"}), mass,
                                             vector3In(com, {"parallel_axis", "com"})));
      },
      py::arg("inertia"), py::arg("mass"), py::arg("com"),
      "Inertia about the frame origin from the inertia about the centre of mass (Steiner).");
  m.def(
      "angular_velocity_from_angle_rates",
      [](const ArrayIn& angles, const ArrayIn& rates) {
        const Where w{"angular_velocity_from_angle_rates", "zyx_angles"};
        return toArray1(rmath::angular_velocity_from_angle_rates(
            vector3In(angles, w), vector3In(rates, {w.function, "zyx_angle_rates"})));
      },
      py::arg("zyx_angles"), py::arg("zyx_angle_rates"),
      "Body-frame angular velocity (rad/s) of ZYX Euler angles and their rates.");
  m.def(
      "global_angular_velocity_from_rates",
      [](const ArrayIn& angles, const ArrayIn& rates) {
        const Where w{"global_angular_velocity_from_rates", "zyx_angles"};
        return toArray1(rmath::global_angular_velocity_from_rates(
            vector3In(angles, w), vector3In(rates, {w.function, "zyx_rates"})));
      },
      py::arg("zyx_angles"), py::arg("zyx_rates"),
      "Base-frame angular velocity (rad/s) of ZYX Euler angles and their rates.");
  m.def(
      "angular_acceleration_from_angle_rates",
      [](const ArrayIn& angles, const ArrayIn& rates, const ArrayIn& rates_dot) {
        const char* fn = "angular_acceleration_from_angle_rates";
        return toArray1(rmath::angular_acceleration_from_angle_rates(
            vector3In(angles, {fn, "zyx_angles"}), vector3In(rates, {fn, "zyx_angle_rates"}),
            vector3In(rates_dot, {fn, "zyx_angle_rates_dot"})));
      },
      py::arg("zyx_angles"), py::arg("zyx_angle_rates"), py::arg("zyx_angle_rates_dot"),
      "Body-frame angular acceleration (rad/s^2) of ZYX Euler angles.");

  m.def(
      "LinSolveGaussElimPivot",
      [](const ArrayIn& A, const ArrayIn& b, const ArrayOut& x) {
        const char* fn = "LinSolveGaussElimPivot";
        const VectorNd b_value = vectorIn(b, {fn, "b"});
        VectorOut x_out(x, {fn, "x"}, b_value.size(), "b.size");
        const bool solved =
            rmath::LinSolveGaussElimPivot(matrixIn(A, {fn, "A"}), b_value, x_out.value);
        x_out.store();
        return solved;
      },
      py::arg("A"), py::arg("b"), py::arg("x"),
      "Solves A x = b into x by Gaussian elimination with column pivoting; False if singular.");
  m.def(
      "lin_solve_gauss_elim_pivot",
      [](const ArrayIn& A, const ArrayIn& b) -> py::object {
        const char* fn = "lin_solve_gauss_elim_pivot";
        VectorNd x;
        if (!rmath::LinSolveGaussElimPivot(matrixIn(A, {fn, "A"}), vectorIn(b, {fn, "b"}), x))
          return py::none();
        return toArray1(x);
      },
      py::arg("A"), py::arg("b"), "x with A x = b, or None when A is singular.");
}

// --------------------------------------------------------------- sparse H

void bindSparse(py::module_& m) {
  m.def(
      "SparseFactorizeLTL",
      [](const Model& model, const ArrayOut& H) {
        MatrixOut h(H, {"SparseFactorizeLTL", "H"}, model.qdot_size, model.qdot_size,
                    "model.qdot_size x model.qdot_size");
        rmath::SparseFactorizeLTL(model, h.value);
        h.store();
      },
      py::arg("model"), py::arg("H"),
      "Overwrites H (the joint-space inertia matrix) with its L of H = L^T L (Featherstone 6.3).");
  m.def(
      "sparse_factorize_ltl",
      [](const Model& model, const ArrayIn& H) {
        MatrixNd L = matrixIn(H, {"sparse_factorize_ltl", "H"});
        rmath::SparseFactorizeLTL(model, L);
        return toArray2(L);
      },
      py::arg("model"), py::arg("H"), "L with H = L^T L (a new array).");

  using SparseOp = void (*)(const Model&, const MatrixNd&, VectorNd&);
  struct Op {
    const char* rbdl_name;
    const char* python_name;
    SparseOp op;
    const char* doc;
  };
  static const Op ops[] = {
      {"SparseMultiplyHx", "sparse_multiply_hx", &rmath::SparseMultiplyHx, "x <- H x = L^T L x."},
      {"SparseMultiplyLx", "sparse_multiply_lx", &rmath::SparseMultiplyLx, "x <- L x."},
      {"SparseMultiplyLTx", "sparse_multiply_ltx", &rmath::SparseMultiplyLTx, "x <- L^T x."},
      {"SparseSolveLx", "sparse_solve_lx", &rmath::SparseSolveLx, "Solves L x = b, x holds b."},
      {"SparseSolveLTx", "sparse_solve_ltx", &rmath::SparseSolveLTx,
       "Solves L^T x = b, x holds b."},
  };
  for (const Op& op : ops) {
    m.def(
        op.rbdl_name,
        [op](const Model& model, const ArrayIn& L, const ArrayOut& x) {
          VectorOut x_out(x, {op.rbdl_name, "x"}, model.qdot_size, "model.qdot_size");
          op.op(model, matrixIn(L, {op.rbdl_name, "L"}), x_out.value);
          x_out.store();
        },
        py::arg("model"), py::arg("L"), py::arg("x"), op.doc);
    m.def(
        op.python_name,
        [op](const Model& model, const ArrayIn& L, const ArrayIn& x) {
          VectorNd value = vectorIn(x, {op.python_name, "x"});
          op.op(model, matrixIn(L, {op.python_name, "L"}), value);
          return toArray1(value);
        },
        py::arg("model"), py::arg("L"), py::arg("x"), "As the RBDL form, returning a new array.");
  }
  // RBDL declares these without the vector they multiply and never implemented
  // them; they raise RBDLMissingImplementationError as in C++.
  using Unimplemented = void (*)(Model&, MatrixNd&);
  static const std::pair<const char*, Unimplemented> unimplemented[] = {
      {"SparseMultiplyHx", &rmath::SparseMultiplyHx},
      {"SparseMultiplyLx", &rmath::SparseMultiplyLx},
      {"SparseMultiplyLTx", &rmath::SparseMultiplyLTx}};
  for (const auto& entry : unimplemented) {
    m.def(
        entry.first,
        [entry](Model& model, const ArrayIn& L) {
          MatrixNd value = matrixIn(L, {entry.first, "L"});
          entry.second(model, value);
        },
        py::arg("model"), py::arg("L"), "RBDL's declaration without x: not implemented.");
  }
}

// ---------------------------------------------------------------- bodies

void bindBodies(py::module_& m) {
  py::class_<Body> body(m, "Body",
                        "A rigid body: mass (kg), centre of mass (m, body frame) and rotational "
                        "inertia about the centre of mass (kg m^2, body axes).");
  body.def(py::init<>(), "A body without mass.")
      .def(py::init([](double mass, const ArrayIn& com, const ArrayIn& inertia) {
             const Vector3d c = vector3In(com, {"Body", "com"});
             // RBDL's two constructors: a 3-vector is put on the diagonal as it is
             // ("gyration radii"), a 3x3 matrix is the inertia about the centre of mass.
             if (ndimOf(inertia) == 1)
               return Body(mass, c, vector3In(inertia, {"Body", "inertia"}));
             return Body(mass, c, matrix3In(inertia, {"Body", "inertia"}));
           }),
           py::arg("mass"), py::arg("com"), py::arg("inertia"),
           "Body of mass (kg) with centre of mass com (m) and inertia about the centre of mass: a "
           "3x3 matrix (kg m^2), or a 3-vector put on its diagonal as it is (RBDL's gyration "
           "radii constructor).")
      .def_static(
          "fromMassComInertia",
          [](double mass, const ArrayIn& com, const ArrayIn& inertia) {
            return Body(mass, vector3In(com, {"Body.fromMassComInertia", "com"}),
                        matrix3In(inertia, {"Body.fromMassComInertia", "inertia"}));
          },
          py::arg("mass"), py::arg("com"), py::arg("inertia"),
          "RBDL's name: mass (kg), centre of mass (m), 3x3 inertia about it (kg m^2).")
      .def_static(
          "fromMassComGyration",
          [](double mass, const ArrayIn& com, const ArrayIn& gyration) {
            return Body(mass, vector3In(com, {"Body.fromMassComGyration", "com"}),
                        vector3In(gyration, {"Body.fromMassComGyration", "gyration_radii"}));
          },
          py::arg("mass"), py::arg("com"), py::arg("gyration_radii"),
          "RBDL's name: the three values go on the inertia's diagonal as they are.")
      .def_readwrite("mMass", &Body::mMass, "Mass (kg).");
  defFixedMember(body, "mCenterOfMass", &Body::mCenterOfMass, "Body.mCenterOfMass",
                 "Centre of mass (m, body frame; view).");
  defFixedMember(body, "mInertia", &Body::mInertia, "Body.mInertia",
                 "Inertia about the centre of mass (kg m^2, body axes; view).");
  body.def_readwrite("mIsVirtual", &Body::mIsVirtual,
                     "True for the mass-less bodies that emulate multi-DoF joints.")
      .def("Join", &Body::Join, py::arg("transform"), py::arg("other_body"),
           "Merges other_body, whose frame is `transform` from this body's frame.")
      .def("Separate", &Body::Separate, py::arg("transform"), py::arg("other_body"),
           "Removes a body joined before with the same transform.")
      .def_static(
          "TransformInertiaToBodyFrame",
          [](const ArrayIn& inertia, const ArrayIn& rotation) {
            const char* fn = "Body.TransformInertiaToBodyFrame";
            return toArray2(Body::TransformInertiaToBodyFrame(
                matrix3In(inertia, {fn, "inertia"}), matrix3In(rotation, {fn, "rotation"})));
          },
          py::arg("inertia"), py::arg("rotation"),
          "R I R^T: an inertia from a frame whose axes are the columns of R (body coordinates).")
      .def("__repr__", [](const Body& b) {
        std::ostringstream text;
        text << "Body(mass=" << b.mMass << ", com=" << formatVector(b.mCenterOfMass)
             << ", inertia diagonal=" << formatVector(b.mInertia.diagonal()) << ")";
        return text.str();
      });

  py::class_<FixedBody> fixed(m, "FixedBody",
                              "A body attached by a fixed joint, merged into its movable parent.");
  fixed.def(py::init<>()).def_readwrite("mMass", &FixedBody::mMass, "Mass (kg).");
  defFixedMember(fixed, "mCenterOfMass", &FixedBody::mCenterOfMass, "FixedBody.mCenterOfMass",
                 "Centre of mass (m, own frame; view).");
  defFixedMember(fixed, "mInertia", &FixedBody::mInertia, "FixedBody.mInertia",
                 "Inertia about the centre of mass (kg m^2; view).");
  fixed.def_readwrite("mMovableParent", &FixedBody::mMovableParent)
      .def_readwrite("mParentTransform", &FixedBody::mParentTransform,
                     "Transform from the movable parent's frame to this body's frame.")
      .def_readwrite("mBaseTransform", &FixedBody::mBaseTransform,
                     "Transform from base to this body (after the last kinematics update).")
      .def_static("CreateFromBody", &FixedBody::CreateFromBody, py::arg("body"))
      .def("ToBody", &FixedBody::ToBody);
}

// ---------------------------------------------------------------- joints

void bindJoints(py::module_& m) {
  // RBDL's C++ names, also as module attributes: sinew.JointTypeRevoluteX.
  py::enum_<JointType> type(m, "JointType", "Joint types, in RBDL's order.");
  for (int i = rbd::JointTypeUndefined; i <= rbd::JointTypeCustom; ++i) {
    const std::string name = std::string("JointType") + rbd::JointMap[i].name;
    type.value(name.c_str(), static_cast<JointType>(i));
  }
  type.export_values();

  py::class_<Joint> joint(m, "Joint",
                          "A joint; its motion subspace holds one spatial axis [angular; linear] "
                          "per degree of freedom, in child coordinates.");
  joint.def(py::init<>(), "An undefined joint.")
      .def(py::init<JointType>(), py::arg("joint_type"),
           "A joint of the given type with its canonical axes (not Revolute, Prismatic, Custom).")
      .def(py::init<JointType, int>(), py::arg("joint_type"), py::arg("degrees_of_freedom"),
           "JointTypeCustom with the given number of degrees of freedom.")
      .def(py::init([](JointType type, const ArrayIn& axis) {
             return Joint(type, vector3In(axis, {"Joint", "joint_axis"}));
           }),
           py::arg("joint_type"), py::arg("joint_axis"),
           "JointTypeRevolute or JointTypePrismatic about / along a unit axis.")
      .def(py::init([](py::args axes) {
             std::vector<SpatialVector> list;
             for (size_t i = 0; i < axes.size(); ++i)
               list.push_back(vector6In(ArrayIn{py::reinterpret_borrow<py::object>(axes[i])},
                                        {"Joint", "axis"}));
             switch (list.size()) {
               case 1:
                 return Joint(list[0]);
               case 2:
                 return Joint(list[0], list[1]);
               case 3:
                 return Joint(list[0], list[1], list[2]);
               case 4:
                 return Joint(list[0], list[1], list[2], list[3]);
               case 5:
                 return Joint(list[0], list[1], list[2], list[3], list[4]);
               case 6:
                 return Joint(list[0], list[1], list[2], list[3], list[4], list[5]);
               default:
                 throw rbd::Errors::RBDLInvalidParameterError(
                     "Joint: expected 1 to 6 spatial axes, got " + std::to_string(list.size()));
             }
           }),
           "A joint from 1 to 6 spatial axes (6-vectors [angular; linear]), as RBDL.")
      .def_static(
          "fromJointType", [](JointType type) { return Joint(type); }, py::arg("joint_type"),
          "RBDL's name for Joint(joint_type).")
      .def_static(
          "fromJointAxes",
          [](const ArrayIn& axes) {
            const std::vector<SpatialVector> list =
                vector6ListIn(axes, {"Joint.fromJointAxes", "axes"});
            py::tuple args(list.size());
            for (size_t i = 0; i < list.size(); ++i)
              args[i] = toArray1(list[i]);
            return py::type::of<Joint>()(*args);
          },
          py::arg("axes"), "RBDL's name: a joint from a k x 6 array of spatial axes (1 <= k <= 6).")
      .def_readonly("mJointType", &Joint::mJointType)
      .def_readonly("mDoFCount", &Joint::mDoFCount)
      .def_readonly("q_index", &Joint::q_index, "Index of the joint's first coordinate in q.")
      .def_readonly("custom_joint_index", &Joint::custom_joint_index)
      .def_property_readonly(
          "mJointAxes",
          [](const Joint& j) {
            return toArrayRows(std::vector<SpatialVector>(j.mJointAxes.begin(),
                                                          j.mJointAxes.begin() + j.mDoFCount),
                               6);
          },
          "The spatial axes, mDoFCount x 6 (a copy).")
      .def(
          "getJointAxis",
          [](const Joint& j, unsigned int i) {
            if (i >= j.mDoFCount)
              throw rbd::Errors::RBDLInvalidParameterError(
                  "Joint.getJointAxis: axis " + std::to_string(i) +
                  " does not exist (the joint has " + std::to_string(j.mDoFCount) +
                  " degrees of freedom)");
            return toArray1(j.mJointAxes[i]);
          },
          py::arg("index"), "Spatial axis of degree of freedom `index` (6,).")
      .def(
          "validate_spatial_axis",
          [](Joint& j, const ArrayIn& axis) {
            SpatialVector value = vector6In(axis, {"Joint.validate_spatial_axis", "axis"});
            return j.validate_spatial_axis(value);
          },
          py::arg("axis"),
          "True when exactly one of the rotational and translational parts is non-zero.")
      .def("__repr__", [](const Joint& j) {
        return std::string("Joint(") + rbd::JointMap[j.mJointType].name +
               ", dofs=" + std::to_string(j.mDoFCount) + ")";
      });

  py::list joint_map;
  for (int i = rbd::JointTypeUndefined; i <= rbd::JointTypeCustom; ++i)
    joint_map.append(py::make_tuple(rbd::JointMap[i].name, rbd::JointMap[i].abbr));
  m.attr("JointMap") = joint_map;
  py::list axis_map;
  for (const char* name : rbd::AxisMap)
    axis_map.append(name);
  m.attr("AxisMap") = axis_map;

  m.def(
      "jcalc",
      [](Model& model, unsigned int joint_id, const ArrayIn& q, const ArrayIn& qdot) {
        const char* fn = "jcalc";
        checkJointId(fn, model, joint_id);
        const VectorNd q_value = vectorIn(q, {fn, "q"}), qdot_value = vectorIn(qdot, {fn, "qdot"});
        checkSize(fn, "q", q_value, model.q_size, "model.q_size");
        checkSize(fn, "qdot", qdot_value, model.qdot_size, "model.qdot_size");
        rbd::jcalc(model, joint_id, q_value, qdot_value);
      },
      py::arg("model"), py::arg("joint_id"), py::arg("q"), py::arg("qdot"),
      "Joint calculation on the model's state: X_J, X_lambda, S, v_J and c_J of joint joint_id.");
  m.def(
      "jcalc_XJ",
      [](Model& model, unsigned int joint_id, const ArrayIn& q) {
        const char* fn = "jcalc_XJ";
        checkJointId(fn, model, joint_id);
        const VectorNd q_value = vectorIn(q, {fn, "q"});
        checkSize(fn, "q", q_value, model.q_size, "model.q_size");
        return rbd::jcalc_XJ(model, joint_id, q_value);
      },
      py::arg("model"), py::arg("joint_id"), py::arg("q"),
      "Joint transform X_J of a one-DoF joint (Revolute*, Prismatic, Helical).");
  m.def(
      "jcalc_X_lambda_S",
      [](Model& model, unsigned int joint_id, const ArrayIn& q) {
        const char* fn = "jcalc_X_lambda_S";
        checkJointId(fn, model, joint_id);
        const VectorNd q_value = vectorIn(q, {fn, "q"});
        checkSize(fn, "q", q_value, model.q_size, "model.q_size");
        rbd::jcalc_X_lambda_S(model, joint_id, q_value);
      },
      py::arg("model"), py::arg("joint_id"), py::arg("q"),
      "Position-level joint calculation on the model's state: X_lambda and S.");
}

// ---------------------------------------------------------- custom joints

/// A CustomJoint implemented in Python. The Python methods return what RBDL's
/// contract makes a C++ custom joint write into the Model:
///   jcalc(model, joint_id, q, qdot) -> (X_J, v_J, c_J)
///   jcalc_X_lambda_S(model, joint_id, q) -> X_J
/// and this class writes them (X_lambda = X_J X_T for the latter).
class PythonCustomJoint : public rbd::CustomJoint {
 public:
  explicit PythonCustomJoint(unsigned int degrees_of_freedom) {
    mDoFCount = degrees_of_freedom;
    S = MatrixNd::Zero(6, degrees_of_freedom);
    d_u = VectorNd::Zero(degrees_of_freedom);
  }

  void jcalc(Model& model, unsigned int joint_id, const VectorNd& q,
             const VectorNd& qdot) override {
    py::gil_scoped_acquire gil;
    py::object result = override("jcalc")(py::cast(&model, py::return_value_policy::reference),
                                          joint_id, toArray1(q), toArray1(qdot));
    py::tuple values = result.cast<py::tuple>();
    if (values.size() != 3) throw py::type_error("CustomJoint.jcalc must return (X_J, v_J, c_J)");
    model.X_J[joint_id] = values[0].cast<SpatialTransform>();
    model.v_J[joint_id] = vector6In(ArrayIn{py::reinterpret_borrow<py::object>(values[1])},
                                    {"CustomJoint.jcalc", "v_J"});
    model.c_J[joint_id] = vector6In(ArrayIn{py::reinterpret_borrow<py::object>(values[2])},
                                    {"CustomJoint.jcalc", "c_J"});
  }

  void jcalc_X_lambda_S(Model& model, unsigned int joint_id, const VectorNd& q) override {
    py::gil_scoped_acquire gil;
    py::object result = override("jcalc_X_lambda_S")(
        py::cast(&model, py::return_value_policy::reference), joint_id, toArray1(q));
    const SpatialTransform X_J = result.cast<SpatialTransform>();
    model.X_J[joint_id] = X_J;
    model.X_lambda[joint_id] = X_J * model.X_T[joint_id];
  }

 private:
  py::function override(const char* name) {
    py::function function = py::get_override(static_cast<const rbd::CustomJoint*>(this), name);
    if (!function)
      throw rbd::Errors::RBDLMissingImplementationError(std::string("CustomJoint.") + name +
                                                        " is not implemented by the subclass");
    return function;
  }
};

void bindCustomJoint(py::module_& m) {
  py::class_<rbd::CustomJoint, PythonCustomJoint>(
      m, "CustomJoint",
      "Base class of joints written in Python (RBDL's CustomJoint). Subclasses call "
      "CustomJoint.__init__(self, dofs), set S (6 x dofs motion subspace, child coordinates) and "
      "implement jcalc(model, joint_id, q, qdot) -> (X_J, v_J, c_J) and "
      "jcalc_X_lambda_S(model, joint_id, q) -> X_J. They work with the RBDL-style functions; add "
      "them with Model.AddBodyCustomJoint.")
      .def(py::init<unsigned int>(), py::arg("degrees_of_freedom"))
      .def_readonly("mDoFCount", &rbd::CustomJoint::mDoFCount)
      .def_property(
          "S", [](const rbd::CustomJoint& j) { return toArray2(j.S); },
          [](rbd::CustomJoint& j, const ArrayIn& value) {
            const MatrixNd S = matrixIn(value, {"CustomJoint.S", "value"});
            if (S.rows() != 6 || S.cols() != j.mDoFCount) {
              std::ostringstream msg;
              msg << "CustomJoint.S: argument value has shape (" << S.rows() << ", " << S.cols()
                  << "), expected (6, " << j.mDoFCount << ")";
              throw rbd::Errors::RBDLSizeMismatchError(msg.str());
            }
            j.S = S;
          },
          "Motion subspace (6 x mDoFCount, child coordinates); a copy.");
}

// ----------------------------------------------------------------- model

/// Read-only copy of a per-body list of spatial vectors of the model's state.
template <typename Member>
void defRows(py::class_<Model>& cls, const char* name, Member member, Eigen::Index width,
             const char* doc) {
  cls.def_property_readonly(
      name, [member, width](const Model& model) { return toArrayRows(model.*member, width); }, doc);
}

template <typename Member>
void defStack(py::class_<Model>& cls, const char* name, Member member, Eigen::Index rows,
              Eigen::Index cols, const char* doc) {
  cls.def_property_readonly(
      name,
      [member, rows, cols](const Model& model) { return toArrayStack(model.*member, rows, cols); },
      doc);
}

void bindModel(py::module_& m) {
  py::class_<Model> model(
      m, "Model",
      "The multibody model (topology, inertial parameters) and, as in RBDL, the state written by "
      "the RBDL-style functions (v, a, X_base, ...). Gravity default (0, -9.81, 0) m/s^2. List "
      "attributes (mBodies, mJoints, X_base, ...) are copies: change bodies with the Set* "
      "methods.");
  model.def(py::init<>())
      .def("AddBody", &Model::AddBody, py::arg("parent_id"), py::arg("joint_frame"),
           py::arg("joint"), py::arg("body"), py::arg("body_name") = "",
           "Adds body to parent_id through joint, whose frame is joint_frame relative to the "
           "parent's frame. Returns the new body's id (a fixed-body id for fixed joints).")
      .def("AddBodySphericalJoint", &Model::AddBodySphericalJoint, py::arg("parent_id"),
           py::arg("joint_frame"), py::arg("joint"), py::arg("body"), py::arg("body_name") = "")
      .def("AppendBody", &Model::AppendBody, py::arg("joint_frame"), py::arg("joint"),
           py::arg("body"), py::arg("body_name") = "", "AddBody to the body added last.")
      .def("AddBodyCustomJoint", &Model::AddBodyCustomJoint, py::arg("parent_id"),
           py::arg("joint_frame"), py::arg("custom_joint"), py::arg("body"),
           py::arg("body_name") = "", py::keep_alive<1, 4>(),
           "Adds a body moved by a CustomJoint written in Python (kept alive by the model).")
      .def(
          "GetBodyId",
          [](const Model& self, const std::string& name) { return self.GetBodyId(name.c_str()); },
          py::arg("body_name"),
          "Id of a named body, or 2**32 - 1 (numpy.iinfo(numpy.uint32).max) if unknown.")
      .def("GetBodyName", &Model::GetBodyName, py::arg("body_id"))
      .def("IsFixedBodyId", &Model::IsFixedBodyId, py::arg("body_id"))
      .def("IsBodyId", &Model::IsBodyId, py::arg("body_id"))
      .def("GetParentBodyId", &Model::GetParentBodyId, py::arg("body_id"),
           "Parent of a body, skipping the virtual bodies of emulated joints.")
      .def("GetJointFrame", &Model::GetJointFrame, py::arg("body_id"),
           "Joint frame of a body relative to its (non-virtual) parent.")
      .def("SetJointFrame", &Model::SetJointFrame, py::arg("body_id"), py::arg("transform"))
      .def(
          "GetQuaternion",
          [](const Model& self, unsigned int i, const ArrayIn& q) {
            return self.GetQuaternion(i, vectorIn(q, {"GetQuaternion", "Q"}));
          },
          py::arg("body_id"), py::arg("q"), "Quaternion of spherical joint body_id read from q.")
      .def(
          "SetQuaternion",
          [](const Model& self, unsigned int i, py::handle quat, const ArrayOut& q) {
            VectorOut q_out(q, {"SetQuaternion", "Q"}, self.q_size, "model.q_size");
            self.SetQuaternion(i, quaternionIn(quat, {"SetQuaternion", "quat"}), q_out.value);
            q_out.store();
          },
          py::arg("body_id"), py::arg("quat"), py::arg("q"),
          "Writes the quaternion (Quaternion or (x, y, z, w)) of spherical joint body_id into q.")
      .def("UpdateInertiaMatrixForBody", &Model::UpdateInertiaMatrixForBody, py::arg("body_id"))
      .def("SetBodyMass", &Model::SetBodyMass, py::arg("body_id"), py::arg("mass"), "Mass in kg.")
      .def(
          "SetBodyInertia",
          [](Model& self, unsigned int id, const ArrayIn& inertia) {
            self.SetBodyInertia(id, matrix3In(inertia, {"SetBodyInertia", "inertia"}));
          },
          py::arg("body_id"), py::arg("inertia"), "Inertia about the centre of mass (kg m^2).")
      .def(
          "SetBodyCenterOfMass",
          [](Model& self, unsigned int id, const ArrayIn& com) {
            self.SetBodyCenterOfMass(id, vector3In(com, {"SetBodyCenterOfMass", "com"}));
          },
          py::arg("body_id"), py::arg("com"), "Centre of mass (m, body frame).")
      .def(
          "SetBodyInertialParameters",
          [](Model& self, unsigned int id, double mass, const ArrayIn& inertia,
             const ArrayIn& com) {
            const char* fn = "SetBodyInertialParameters";
            self.SetBodyInertialParameters(id, mass, matrix3In(inertia, {fn, "inertia"}),
                                           vector3In(com, {fn, "com"}));
          },
          py::arg("body_id"), py::arg("mass"), py::arg("inertia"), py::arg("com"))
      .def_readonly("dof_count", &Model::dof_count)
      .def_readonly("q_size", &Model::q_size)
      .def_readonly("qdot_size", &Model::qdot_size)
      .def_readonly("previously_added_body_id", &Model::previously_added_body_id)
      .def_readonly("fixed_body_discriminator", &Model::fixed_body_discriminator,
                    "Ids of fixed bodies start here.")
      .def_readonly("mFixedJointCount", &Model::mFixedJointCount)
      .def_readonly("lambda_", &Model::lambda, "Parent of each body (RBDL's `lambda`).")
      .def_readonly("lambda_q", &Model::lambda_q)
      .def_readonly("mu", &Model::mu, "Children of each body.")
      .def_property_readonly(
          "mJoints", [](const Model& self) { return self.mJoints; }, "The joints (copies).")
      .def_readonly("mJointUpdateOrder", &Model::mJointUpdateOrder)
      .def_property_readonly(
          "X_T", [](const Model& self) { return self.X_T; },
          "Fixed transform from each parent's frame to the joint (copies).")
      .def_readonly("multdof3_w_index", &Model::multdof3_w_index,
                    "Index in q of the w component of each spherical joint's quaternion.")
      .def_property_readonly(
          "I", [](const Model& self) { return self.I; },
          "Spatial inertia of each body in its own frame (copies).")
      .def_property_readonly(
          "mFixedBodies", [](const Model& self) { return self.mFixedBodies; }, "Copies.")
      .def_property_readonly(
          "mBodies", [](const Model& self) { return self.mBodies; },
          "The bodies (copies: change them with the Set* methods).")
      .def_readonly("mBodyNameMap", &Model::mBodyNameMap)
      .def_property_readonly(
          "X_J", [](const Model& self) { return self.X_J; },
          "Joint transforms of the last update (copies).")
      .def_property_readonly(
          "X_lambda", [](const Model& self) { return self.X_lambda; },
          "Parent-to-child transforms of the last update (copies).")
      .def_property_readonly(
          "X_base", [](const Model& self) { return self.X_base; },
          "Base-to-body transforms of the last update (copies).")
      .def_property_readonly(
          "Ic", [](const Model& self) { return self.Ic; },
          "Composite inertias of the last CRBA (copies).")
      .def_property_readonly(
          "d", [](const Model& self) { return toArray1(self.d); }, "ABA's D of 1-DoF joints.")
      .def_property_readonly(
          "u", [](const Model& self) { return toArray1(self.u); }, "ABA's u of 1-DoF joints.");
  defFixedMember(model, "gravity", &Model::gravity, "Model.gravity",
                 "Gravity (m/s^2, base coordinates; view).");
  using SVs = std::vector<rbd::Data::SpatialVector> rbd::Data::*;
  struct Rows {
    const char* name;
    SVs member;
    const char* doc;
  };
  static const Rows rows[] = {
      {"v", &rbd::Data::v, "Spatial velocity of each body (body coordinates), n x 6."},
      {"a", &rbd::Data::a, "Spatial acceleration of each body (body coordinates), n x 6."},
      {"v_J", &rbd::Data::v_J, "Joint velocities S qdot (child coordinates), n x 6."},
      {"c_J", &rbd::Data::c_J, "Joint bias accelerations (child coordinates), n x 6."},
      {"S", &rbd::Data::S, "Motion subspace of 1-DoF joints, n x 6."},
      {"c", &rbd::Data::c, "ABA's velocity-product accelerations, n x 6."},
      {"pA", &rbd::Data::pA, "ABA's bias forces, n x 6."},
      {"U", &rbd::Data::U, "ABA's U of 1-DoF joints, n x 6."},
      {"f", &rbd::Data::f, "RNEA's body forces (body coordinates), n x 6."},
      {"hc", &rbd::Data::hc, "Composite momenta, n x 6."},
      {"hdotc", &rbd::Data::hdotc, "Rates of the composite momenta, n x 6."},
  };
  for (const Rows& r : rows)
    defRows(model, r.name, static_cast<SVs>(r.member), 6, r.doc);
  defRows(model, "multdof3_u", &rbd::Data::multdof3_u, 3, "ABA's u of 3-DoF joints, n x 3.");
  defStack(model, "IA", &rbd::Data::IA, 6, 6, "Articulated inertias, n x 6 x 6.");
  defStack(model, "multdof3_S", &rbd::Data::multdof3_S, 6, 3,
           "Motion subspace of 3-DoF joints, n x 6 x 3.");
  defStack(model, "multdof3_U", &rbd::Data::multdof3_U, 6, 3,
           "ABA's U of 3-DoF joints, n x 6 x 3.");
  defStack(model, "multdof3_Dinv", &rbd::Data::multdof3_Dinv, 3, 3,
           "ABA's D^-1 of 3-DoF joints, n x 3 x 3.");
  model.def("__repr__", [](const Model& self) {
    std::ostringstream text;
    text << "sinew.Model(q_size=" << self.q_size << ", qdot_size=" << self.qdot_size
         << ", bodies=" << self.mBodies.size() << ", fixed bodies=" << self.mFixedBodies.size()
         << ")";
    return text.str();
  });
}

}  // namespace

void bindMathModel(py::module_& m) {
  bindSpatialAlgebra(m);
  bindBodies(m);
  bindJoints(m);
  bindCustomJoint(m);
  bindModel(m);
  bindSparse(m);
}

}  // namespace sinew_python
