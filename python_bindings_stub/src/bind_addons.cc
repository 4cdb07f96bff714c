// The URDF reader, the geometry curves and the Millard 2016 torque muscles
// (each only when its add-on was built).
#include "bindings.h"

#include <iostream>
#include <memory>
#include <sstream>

#ifdef SINEW_PYTHON_URDFREADER
#include <rbdl/addons/urdfreader/urdfreader.h>
#endif
#ifdef SINEW_PYTHON_MUSCLE
#include <rbdl/addons/geometry/geometry.h>
#include <rbdl/addons/muscle/muscle.h>
#endif

namespace sinew_python {

using rbd::Model;
using rmath::MatrixNd;
using rmath::VectorNd;

namespace {

#ifdef SINEW_PYTHON_URDFREADER
namespace A = RigidBodyDynamics::Addons;

/// A str or os.PathLike as a file name.
std::string pathString(const py::object& path) {
  return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

A::URDFModelInfo* optionalInfo(const py::object& info) {
  return info.is_none() ? nullptr : &info.cast<A::URDFModelInfo&>();
}

A::URDFReadOptions optionalOptions(const py::object& options) {
  return options.is_none() ? A::URDFReadOptions() : options.cast<A::URDFReadOptions>();
}

void bindUrdf(py::module_& m) {
  py::class_<A::URDFJointInfo>(m, "URDFJointInfo", "What the URDF says about one joint (SI units).")
      .def(py::init<>())
      .def_readonly("name", &A::URDFJointInfo::name)
      .def_readonly("type", &A::URDFJointInfo::type,
                    "revolute, continuous, prismatic, fixed, floating or planar.")
      .def_readonly("parent_link", &A::URDFJointInfo::parent_link)
      .def_readonly("child_link", &A::URDFJointInfo::child_link)
      .def_readonly("body_id", &A::URDFJointInfo::body_id, "Body the joint moves.")
      .def_readonly("q_index", &A::URDFJointInfo::q_index)
      .def_readonly("dof_count", &A::URDFJointInfo::dof_count)
      .def_readonly("has_limits", &A::URDFJointInfo::has_limits)
      .def_readonly("lower", &A::URDFJointInfo::lower, "Position limit (rad or m).")
      .def_readonly("upper", &A::URDFJointInfo::upper, "Position limit (rad or m).")
      .def_readonly("velocity_limit", &A::URDFJointInfo::velocity_limit, "rad/s or m/s.")
      .def_readonly("effort_limit", &A::URDFJointInfo::effort_limit, "N m or N.")
      .def_readonly("damping", &A::URDFJointInfo::damping)
      .def_readonly("friction", &A::URDFJointInfo::friction)
      .def_readonly("is_mimic", &A::URDFJointInfo::is_mimic)
      .def_readonly("mimic_joint", &A::URDFJointInfo::mimic_joint)
      .def_readonly("mimic_multiplier", &A::URDFJointInfo::mimic_multiplier)
      .def_readonly("mimic_offset", &A::URDFJointInfo::mimic_offset)
      .def("__repr__", [](const A::URDFJointInfo& j) {
        return "URDFJointInfo(name='" + j.name + "', type='" + j.type +
               "', body_id=" + std::to_string(j.body_id) + ")";
      });
  py::class_<A::JointLimits>(m, "JointLimits",
                             "Limits of one coordinate (rad or m, per s, N m or N).")
      .def(py::init<>())
      .def_readonly("joint_name", &A::JointLimits::joint_name)
      .def_readonly("lower", &A::JointLimits::lower)
      .def_readonly("upper", &A::JointLimits::upper)
      .def_readonly("velocity", &A::JointLimits::velocity)
      .def_readonly("effort", &A::JointLimits::effort);
  py::class_<A::URDFModelInfo>(m, "URDFModelInfo", "Extra information read from a URDF file.")
      .def(py::init<>())
      .def_readonly("robot_name", &A::URDFModelInfo::robot_name)
      .def_property_readonly(
          "joints", [](const A::URDFModelInfo& info) { return info.joints; },
          "URDFJointInfo of each joint in the order the bodies were added (copies).")
      .def_property_readonly(
          "limits", [](const A::URDFModelInfo& info) { return info.limits; },
          "JointLimits keyed by q index (copies).")
      .def_readonly("warnings", &A::URDFModelInfo::warnings);
  py::class_<A::URDFReadOptions>(m, "URDFReadOptions")
      .def(py::init([](bool reject) {
             A::URDFReadOptions options;
             options.reject_triangle_inequality = reject;
             return options;
           }),
           py::arg("reject_triangle_inequality") = false)
      .def_readwrite("reject_triangle_inequality", &A::URDFReadOptions::reject_triangle_inequality,
                     "Inertias violating the triangle inequality are an error, not a warning.");

  m.def(
      "URDFReadFromFile",
      [](const py::object& filename, Model& model, bool floating_base, bool verbose,
         const py::object& info, const py::object& options) {
        return A::URDFReadFromFile(pathString(filename).c_str(), &model, floating_base, verbose,
                                   optionalInfo(info), optionalOptions(options));
      },
      py::arg("filename"), py::arg("model"), py::arg("floating_base"), py::arg("verbose") = false,
      py::arg("info") = py::none(), py::arg("options") = py::none(),
      "Reads a URDF file into model (RBDL 3.3's call); info (URDFModelInfo), when given, "
      "receives limits, damping and mimic joints. Raises RBDLInvalidFileError or "
      "RBDLFileParseError on failure.");
  m.def(
      "URDFReadFromString",
      [](const std::string& xml, Model& model, bool floating_base, bool verbose,
         const py::object& info, const py::object& options) {
        return A::URDFReadFromString(xml.c_str(), &model, floating_base, verbose,
                                     optionalInfo(info), optionalOptions(options));
      },
      py::arg("model_xml_string"), py::arg("model"), py::arg("floating_base"),
      py::arg("verbose") = false, py::arg("info") = py::none(), py::arg("options") = py::none(),
      "As URDFReadFromFile for a URDF document in a string.");
  m.def(
      "PartialURDFReadFromFile",
      [](const py::object& filename, Model& model, const std::string& root,
         const std::vector<std::string>& tips, bool floating_base, bool verbose) {
        return A::PartialURDFReadFromFile(pathString(filename).c_str(), &model, root, tips,
                                          floating_base, verbose);
      },
      py::arg("filename"), py::arg("model"), py::arg("root_link"), py::arg("tip_links"),
      py::arg("floating_base"), py::arg("verbose") = false,
      "Only the chains from root_link to each of tip_links (its subtree when empty).");
  m.def(
      "PartialURDFReadFromString",
      [](const std::string& xml, Model& model, const std::string& root,
         const std::vector<std::string>& tips, bool floating_base, bool verbose,
         const py::object& info) {
        return A::PartialURDFReadFromString(xml.c_str(), &model, root, tips, floating_base, verbose,
                                            optionalInfo(info));
      },
      py::arg("model_xml_string"), py::arg("model"), py::arg("root_link"), py::arg("tip_links"),
      py::arg("floating_base"), py::arg("verbose") = false, py::arg("info") = py::none());

  m.def(
      "load_urdf",
      [](const py::object& path, bool floating_base) {
        auto model = std::make_unique<Model>();
        A::URDFReadFromFile(pathString(path).c_str(), model.get(), floating_base);
        return model;
      },
      py::arg("path"), py::arg("floating_base") = false,
      "A new Model read from a URDF file (str or os.PathLike). floating_base attaches the root "
      "link with a floating-base joint (q_size = qdot_size + 1).");
  m.def(
      "load_urdf_string",
      [](const std::string& xml, bool floating_base) {
        auto model = std::make_unique<Model>();
        A::URDFReadFromString(xml.c_str(), model.get(), floating_base);
        return model;
      },
      py::arg("model_xml_string"), py::arg("floating_base") = false,
      "A new Model read from a URDF document in a string.");
  m.def(
      "load_urdf_with_info",
      [](const py::object& path, bool floating_base, bool reject_triangle_inequality) {
        auto model = std::make_unique<Model>();
        A::URDFModelInfo info;
        A::URDFReadOptions options;
        options.reject_triangle_inequality = reject_triangle_inequality;
        A::URDFReadFromFile(pathString(path).c_str(), model.get(), floating_base, false, &info,
                            options);
        return py::make_tuple(py::cast(std::move(model)), py::cast(std::move(info)));
      },
      py::arg("path"), py::arg("floating_base") = false,
      py::arg("reject_triangle_inequality") = false,
      "(Model, URDFModelInfo) read from a URDF file: limits, damping, mimic joints, warnings.");
  m.def(
      "load_partial_urdf",
      [](const py::object& path, const std::string& root, const std::vector<std::string>& tips,
         bool floating_base) {
        auto model = std::make_unique<Model>();
        A::PartialURDFReadFromFile(pathString(path).c_str(), model.get(), root, tips,
                                   floating_base);
        return model;
      },
      py::arg("path"), py::arg("root_link"), py::arg("tip_links") = std::vector<std::string>(),
      py::arg("floating_base") = false,
      "A new Model with only the chains from root_link to tip_links (its subtree when empty).");

  // The handler is a Python callable kept by the library; it is replaced by a
  // plain C++ one before the interpreter shuts down.
  m.def(
      "SetURDFWarningHandler",
      [](const py::object& handler) {
        if (handler.is_none()) {
          A::SetURDFWarningHandler(nullptr);
          return;
        }
        if (!PyCallable_Check(handler.ptr()))
          throw py::type_error("SetURDFWarningHandler: handler must be callable or None");
        auto callable = std::make_shared<py::object>(handler);
        A::SetURDFWarningHandler([callable](const std::string& text) {
          py::gil_scoped_acquire gil;
          (*callable)(text);
        });
      },
      py::arg("handler"),
      "Every reader warning is passed to handler(text); None silences them. By default they go "
      "to standard error.");
  py::module_::import("atexit").attr("register")(py::cpp_function([]() {
    A::SetURDFWarningHandler(
        [](const std::string& text) { std::cerr << "urdfreader warning: " << text << std::endl; });
  }));
}
#endif

#ifdef SINEW_PYTHON_MUSCLE
namespace G = RigidBodyDynamics::Addons::Geometry;
namespace M = RigidBodyDynamics::Addons::Muscle;
using Curve = G::SmoothSegmentedFunction;

/// f(x) for a float, element-wise for an array-like.
template <typename F>
py::object scalarOrArray(const py::object& x, const char* fn, F f) {
  if (PyFloat_Check(x.ptr()) || PyLong_Check(x.ptr())) return py::float_(f(x.cast<double>()));
  using Contiguous = py::array_t<double, py::array::c_style | py::array::forcecast>;
  Contiguous in = Contiguous::ensure(x);
  if (!in) {
    PyErr_Clear();
    throw py::type_error(std::string(fn) + ": x must be a real number or an array of them");
  }
  py::array_t<double> out(std::vector<py::ssize_t>(in.shape(), in.shape() + in.ndim()));
  const py::ssize_t n = in.size();
  const double* src = in.data();
  double* dst = out.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i)
    dst[i] = f(src[i]);
  return std::move(out);
}

void bindGeometry(py::module_& m) {
  py::class_<Curve>(m, "SmoothSegmentedFunction",
                    "A C2 curve of quintic Bezier sections, extrapolated linearly outside its "
                    "domain [x0, x1].")
      .def(py::init<>(), "An empty curve (every parameter NaN).")
      .def(py::init([](const ArrayIn& mX, const ArrayIn& mY, double x0, double x1, double y0,
                       double y1, double dydx0, double dydx1, const std::string& name) {
             return Curve(matrixIn(mX, {"SmoothSegmentedFunction", "mX"}),
                          matrixIn(mY, {"SmoothSegmentedFunction", "mY"}), x0, x1, y0, y1, dydx0,
                          dydx1, name);
           }),
           py::arg("mX"), py::arg("mY"), py::arg("x0"), py::arg("x1"), py::arg("y0"), py::arg("y1"),
           py::arg("dydx0"), py::arg("dydx1"), py::arg("name"),
           "From 6 x n control points of n sections, the domain and the end values and slopes.")
      .def(
          "updSmoothSegmentedFunction",
          [](Curve& c, const ArrayIn& mX, const ArrayIn& mY, double x0, double x1, double y0,
             double y1, double dydx0, double dydx1, const std::string& name) {
            const char* fn = "SmoothSegmentedFunction.updSmoothSegmentedFunction";
            c.updSmoothSegmentedFunction(matrixIn(mX, {fn, "mX"}), matrixIn(mY, {fn, "mY"}), x0, x1,
                                         y0, y1, dydx0, dydx1, name);
          },
          py::arg("mX"), py::arg("mY"), py::arg("x0"), py::arg("x1"), py::arg("y0"), py::arg("y1"),
          py::arg("dydx0"), py::arg("dydx1"), py::arg("name"))
      .def("shift", &Curve::shift, py::arg("xShift"), py::arg("yShift"))
      .def("scale", &Curve::scale, py::arg("xScale"), py::arg("yScale"))
      .def(
          "calcValue",
          [](const Curve& c, const py::object& x) {
            return scalarOrArray(x, "calcValue", [&c](double v) { return c.calcValue(v); });
          },
          py::arg("x"), "f(x); element-wise for an array.")
      .def(
          "calcDerivative",
          [](const Curve& c, const py::object& x, int order) {
            return scalarOrArray(x, "calcDerivative",
                                 [&c, order](double v) { return c.calcDerivative(v, order); });
          },
          py::arg("x"), py::arg("order"), "d^order f / dx^order (order 0 to 6); element-wise.")
      .def("calcInverseValue", &Curve::calcInverseValue, py::arg("y"), py::arg("xGuess"),
           "An x with f(x) = y, from the section closest to xGuess; NaN if none.")
      .def("getName", &Curve::getName)
      .def("setName", &Curve::setName, py::arg("name"))
      .def(
          "getCurveDomain", [](const Curve& c) { return toArray1(c.getCurveDomain()); },
          "(first control point x, last control point x).")
      .def("printCurveToCSVFile", &Curve::printCurveToCSVFile, py::arg("path"),
           py::arg("fileNameWithoutExtension"), py::arg("domainMin"), py::arg("domainMax"),
           "Writes x, y, dy/dx, d2y/dx2 to path/fileNameWithoutExtension.csv.")
      .def(
          "calcSampledCurve",
          [](const Curve& c, int max_order, double lo, double hi) {
            return toArray2(c.calcSampledCurve(max_order, lo, hi));
          },
          py::arg("maxOrder"), py::arg("domainMin"), py::arg("domainMax"),
          "Columns x, y, dy/dx, ..., d^maxOrder y/dx^maxOrder.")
      .def(
          "getXControlPoints",
          [](const Curve& c) {
            MatrixNd points;
            c.getXControlPoints(points);
            return toArray2(points);
          },
          "n x 6 x control points (one row per section).")
      .def(
          "getYControlPoints",
          [](const Curve& c) {
            MatrixNd points;
            c.getYControlPoints(points);
            return toArray2(points);
          },
          "n x 6 y control points (one row per section).")
      .def("getArgumentSize", &Curve::getArgumentSize)
      .def("getMaxDerivativeOrder", &Curve::getMaxDerivativeOrder)
      .def("__repr__",
           [](const Curve& c) { return "SmoothSegmentedFunction('" + c.getName() + "')"; });

  using T = G::SegmentedQuinticBezierToolkit;
  py::class_<T>(m, "SegmentedQuinticBezierToolkit", "Quintic Bezier sections (static methods).")
      .def_static("scaleCurviness", &T::scaleCurviness, py::arg("curviness"),
                  "Maps a curviness in [0, 1] to the control-point fraction 0.1 + 0.8 c.")
      .def_static(
          "calcU",
          [](double ax, const ArrayIn& pts, double tol, int max_iter) {
            return T::calcU(ax, vectorIn(pts, {"calcU", "bezierPtsX"}), tol, max_iter);
          },
          py::arg("ax"), py::arg("bezierPtsX"), py::arg("tol"), py::arg("maxIter"),
          "The u in [0, 1] with B_x(u) = ax for six x control points.")
      .def_static(
          "calcIndex",
          [](double x, const ArrayIn& pts) {
            return T::calcIndex(x, matrixIn(pts, {"calcIndex", "bezierPtsX"}));
          },
          py::arg("x"), py::arg("bezierPtsX"),
          "The section of a 6 x n control-point matrix whose x range contains x.")
      .def_static(
          "calcQuinticBezierCurveVal",
          [](double u, const ArrayIn& pts) {
            return T::calcQuinticBezierCurveVal(
                u, vectorIn(pts, {"calcQuinticBezierCurveVal", "pts"}));
          },
          py::arg("u"), py::arg("pts"), "B(u) of one coordinate (six control points).")
      .def_static(
          "calcQuinticBezierCurveDerivU",
          [](double u, const ArrayIn& pts, int order) {
            return T::calcQuinticBezierCurveDerivU(
                u, vectorIn(pts, {"calcQuinticBezierCurveDerivU", "pts"}), order);
          },
          py::arg("u"), py::arg("pts"), py::arg("order"), "d^order B / du^order.")
      .def_static(
          "calcQuinticBezierCurveDerivDYDX",
          [](double u, const ArrayIn& xpts, const ArrayIn& ypts, int order) {
            const char* fn = "calcQuinticBezierCurveDerivDYDX";
            return T::calcQuinticBezierCurveDerivDYDX(u, vectorIn(xpts, {fn, "xpts"}),
                                                      vectorIn(ypts, {fn, "ypts"}), order);
          },
          py::arg("u"), py::arg("xpts"), py::arg("ypts"), py::arg("order"),
          "d^order y / dx^order of a section at u (order 1 to 6).")
      .def_static(
          "calcQuinticBezierCornerControlPoints",
          [](double x0, double y0, double dydx0, double x1, double y1, double dydx1,
             double curviness) {
            return toArray2(
                T::calcQuinticBezierCornerControlPoints(x0, y0, dydx0, x1, y1, dydx1, curviness));
          },
          py::arg("x0"), py::arg("y0"), py::arg("dydx0"), py::arg("x1"), py::arg("y1"),
          py::arg("dydx1"), py::arg("curviness"),
          "6 x 2 control points (x, y) of a corner between two points with given slopes.");
}

/// A curve returned by a factory function: written into `curve` when given.
template <typename Make>
py::object factoryCurve(const py::object& curve, Make make) {
  if (curve.is_none()) {
    Curve result;
    make(result);
    return py::cast(std::move(result));
  }
  make(curve.cast<Curve&>());
  return curve;
}

void bindFactory(py::module_& m) {
  using F = M::TorqueMuscleFunctionFactory;
  py::class_<F> f(m, "TorqueMuscleFunctionFactory",
                  "The normalised curves of torque muscles (static methods; angles in rad, "
                  "torque-velocity curves in w = omega / omega_max). Each returns the curve, or "
                  "updates `curve` when it is given (RBDL's last argument).");
  f.def_static(
      "createAnderson2007ActiveTorqueAngleCurve",
      [](double c2, double c3, const std::string& name, const py::object& curve) {
        return factoryCurve(
            curve, [&](Curve& c) { F::createAnderson2007ActiveTorqueAngleCurve(c2, c3, name, c); });
      },
      py::arg("c2"), py::arg("c3"), py::arg("curveName"), py::arg("curve") = py::none());
  f.def_static(
      "createAnderson2007ActiveTorqueVelocityCurve",
      [](double c4, double c5, double c6, double min_ecc, double max_ecc, const std::string& name,
         const py::object& curve) {
        return factoryCurve(curve, [&](Curve& c) {
          F::createAnderson2007ActiveTorqueVelocityCurve(c4, c5, c6, min_ecc, max_ecc, name, c);
        });
      },
      py::arg("c4"), py::arg("c5"), py::arg("c6"), py::arg("minEccentricMultiplier"),
      py::arg("maxEccentricMultiplier"), py::arg("curveName"), py::arg("curve") = py::none());
  f.def_static(
      "createAnderson2007PassiveTorqueAngleCurve",
      [](double scale, double c1, double b1, double k1, double b2, double k2,
         const std::string& name, const py::object& curve) {
        return factoryCurve(curve, [&](Curve& c) {
          F::createAnderson2007PassiveTorqueAngleCurve(scale, c1, b1, k1, b2, k2, name, c);
        });
      },
      py::arg("scale"), py::arg("c1"), py::arg("b1"), py::arg("k1"), py::arg("b2"), py::arg("k2"),
      py::arg("curveName"), py::arg("curve") = py::none());
  f.def_static(
      "createTorqueVelocityCurve",
      [](double ecc, double half, const std::string& name, const py::object& curve) {
        return factoryCurve(curve,
                            [&](Curve& c) { F::createTorqueVelocityCurve(ecc, half, name, c); });
      },
      py::arg("tvAtEccentricOmegaMax"), py::arg("tvAtHalfConcentricOmegaMax"), py::arg("curveName"),
      py::arg("curve") = py::none(),
      "tv(-1) = tvAtEccentricOmegaMax, tv(0) = 1, tv(0.5) = tvAtHalfConcentricOmegaMax, tv(1) = "
      "0.");
  f.def_static(
      "createTorqueVelocityCurve",
      [](double ecc, double half, double slope_conc, double slope_near_ecc, double slope_ecc,
         double curviness, const std::string& name, const py::object& curve) {
        return factoryCurve(curve, [&](Curve& c) {
          F::createTorqueVelocityCurve(ecc, half, slope_conc, slope_near_ecc, slope_ecc, curviness,
                                       name, c);
        });
      },
      py::arg("tvAtEccentricOmegaMax"), py::arg("tvAtHalfConcentricOmegaMax"),
      py::arg("slopeAtConcentricOmegaMax"), py::arg("slopeNearEccentricOmegaMax"),
      py::arg("slopeAtEccentricOmegaMax"), py::arg("eccentricCurviness"), py::arg("curveName"),
      py::arg("curve") = py::none());
  f.def_static(
      "createPassiveTorqueAngleCurve",
      [](double zero, double one, const std::string& name, const py::object& curve) {
        return factoryCurve(
            curve, [&](Curve& c) { F::createPassiveTorqueAngleCurve(zero, one, name, c); });
      },
      py::arg("angleAtZeroTorque"), py::arg("angleAtOneNormTorque"), py::arg("curveName"),
      py::arg("curve") = py::none(),
      "0 at angleAtZeroTorque with zero slope, 1 at angleAtOneNormTorque.");
  f.def_static(
      "createPassiveTorqueAngleCurve",
      [](double zero, double one, double k_low, double k_one, double curviness,
         const std::string& name, const py::object& curve) {
        return factoryCurve(curve, [&](Curve& c) {
          F::createPassiveTorqueAngleCurve(zero, one, k_low, k_one, curviness, name, c);
        });
      },
      py::arg("angleAtZeroTorque"), py::arg("angleAtOneNormTorque"),
      py::arg("stiffnessAtLowTorque"), py::arg("stiffnessAtOneNormTorque"), py::arg("curviness"),
      py::arg("curveName"), py::arg("curve") = py::none());
  f.def_static(
      "createGaussianShapedActiveTorqueAngleCurve",
      [](double angle, double sigma, const std::string& name, const py::object& curve) {
        return factoryCurve(curve, [&](Curve& c) {
          F::createGaussianShapedActiveTorqueAngleCurve(angle, sigma, name, c);
        });
      },
      py::arg("angleAtOneNormTorque"), py::arg("angularStandardDeviation"), py::arg("curveName"),
      py::arg("curve") = py::none(),
      "exp(-(theta - theta*)^2 / (2 sigma^2)), truncated where it is 1e-3.");
  f.def_static(
      "createGaussianShapedActiveTorqueAngleCurve",
      [](double angle, double sigma, double min_slope, double min_value, double curviness,
         const std::string& name, const py::object& curve) {
        return factoryCurve(curve, [&](Curve& c) {
          F::createGaussianShapedActiveTorqueAngleCurve(angle, sigma, min_slope, min_value,
                                                        curviness, name, c);
        });
      },
      py::arg("angleAtOneNormTorque"), py::arg("angularStandardDeviation"),
      py::arg("minSlopeAtShoulders"), py::arg("minValueAtShoulders"), py::arg("curviness"),
      py::arg("curveName"), py::arg("curve") = py::none());
  f.def_static(
      "createTendonTorqueAngleCurve",
      [](double stretch, const std::string& name, const py::object& curve) {
        return factoryCurve(curve,
                            [&](Curve& c) { F::createTendonTorqueAngleCurve(stretch, name, c); });
      },
      py::arg("angularStretchAtOneNormTorque"), py::arg("curveName"),
      py::arg("curve") = py::none());
  f.def_static(
      "createTendonTorqueAngleCurve",
      [](double stretch, double stiffness, double toe, double curviness, const std::string& name,
         const py::object& curve) {
        return factoryCurve(curve, [&](Curve& c) {
          F::createTendonTorqueAngleCurve(stretch, stiffness, toe, curviness, name, c);
        });
      },
      py::arg("angularStretchAtOneNormTorque"), py::arg("stiffnessAtOneNormTorque"),
      py::arg("normTorqueAtToeEnd"), py::arg("curviness"), py::arg("curveName"),
      py::arg("curve") = py::none());
  f.def_static(
      "createDampingBlendingCurve",
      [](double w, const std::string& name, const py::object& curve) {
        return factoryCurve(curve, [&](Curve& c) { F::createDampingBlendingCurve(w, name, c); });
      },
      py::arg("normAngularVelocityAtMaximumDamping"), py::arg("curveName"),
      py::arg("curve") = py::none(), "C2 sigmoid from 0 to 1.");
}

template <typename Enum>
py::enum_<Enum> namedEnum(py::module_& m, const char* name, const char* const* names, int count,
                          const char* doc) {
  py::enum_<Enum> e(m, name, doc);
  py::list list;
  for (int i = 0; i < count; ++i) {
    e.value(names[i], static_cast<Enum>(i));
    list.append(names[i]);
  }
  e.attr("names") = list;
  return e;
}

/// A result struct: written into `target` when given, returned in any case.
template <typename Struct, typename Fill>
py::object filled(const py::object& target, Fill fill) {
  if (target.is_none()) {
    Struct result;
    fill(result);
    return py::cast(std::move(result));
  }
  fill(target.cast<Struct&>());
  return target;
}

void bindMuscle(py::module_& m) {
  namedEnum<M::DataSet::item>(m, "DataSet", M::DataSet::names, M::DataSet::Last,
                              "Datasets of torque muscle parameters.");
  namedEnum<M::GenderSet::item>(m, "GenderSet", M::GenderSet::names, M::GenderSet::Last, "");
  namedEnum<M::AgeGroupSet::item>(m, "AgeGroupSet", M::AgeGroupSet::names, M::AgeGroupSet::Last,
                                  "");
  namedEnum<M::JointTorqueSet::item>(m, "JointTorqueSet", M::JointTorqueSet::names,
                                     M::JointTorqueSet::Last,
                                     "Joint torque directions (the dataset rows).");
  namedEnum<M::Anderson2007::JointTorque>(m, "Anderson2007", M::Anderson2007::JointTorqueNames,
                                          M::Anderson2007::LastJointTorque,
                                          "The joint torques of the Anderson 2007 dataset.");
  namedEnum<M::Gymnast::JointTorque>(m, "Gymnast", M::Gymnast::JointTorqueNames,
                                     M::Gymnast::LastJointTorque,
                                     "The joint torques of the Gymnast dataset.");

  py::class_<M::SubjectInformation>(m, "SubjectInformation",
                                    "Subject data for the datasets that scale with body size.")
      .def(py::init(
               [](M::GenderSet::item gender, M::AgeGroupSet::item age, double height, double mass) {
                 return M::SubjectInformation{gender, age, height, mass};
               }),
           py::arg("gender") = M::GenderSet::Male,
           py::arg("ageGroup") = M::AgeGroupSet::Young18To25, py::arg("heightInMeters") = 1.7,
           py::arg("massInKg") = 70.)
      .def_readwrite("gender", &M::SubjectInformation::gender)
      .def_readwrite("ageGroup", &M::SubjectInformation::ageGroup)
      .def_readwrite("heightInMeters", &M::SubjectInformation::heightInMeters, "m.")
      .def_readwrite("massInKg", &M::SubjectInformation::massInKg, "kg.");

  using S = M::TorqueMuscleSummary;
  py::class_<S>(m, "TorqueMuscleSummary",
                "Torque, its parts and the curve values of one evaluation.")
      .def(py::init<>())
      .def_readwrite("fiberAngle", &S::fiberAngle, "rad.")
      .def_readwrite("fiberAngularVelocity", &S::fiberAngularVelocity,
                     "rad/s, positive concentric.")
      .def_readwrite("activation", &S::activation)
      .def_readwrite("fiberPassiveTorqueAngleMultiplier", &S::fiberPassiveTorqueAngleMultiplier)
      .def_readwrite("fiberActiveTorqueAngleMultiplier", &S::fiberActiveTorqueAngleMultiplier)
      .def_readwrite("fiberTorqueAngularVelocityMultiplier",
                     &S::fiberTorqueAngularVelocityMultiplier)
      .def_readwrite("fiberNormalizedDampingTorque", &S::fiberNormalizedDampingTorque)
      .def_readwrite("fiberTorque", &S::fiberTorque, "N m.")
      .def_readwrite("jointTorque", &S::jointTorque, "N m.");

  using I = M::TorqueMuscleInfo;
  py::class_<I> info(m, "TorqueMuscleInfo",
                     "Everything about one evaluation, with the analytic first derivatives (SI).");
  info.def(py::init<>());
#define SINEW_INFO_FIELD(field) info.def_readwrite(#field, &I::field)
  SINEW_INFO_FIELD(jointAngle);
  SINEW_INFO_FIELD(jointAngularVelocity);
  SINEW_INFO_FIELD(fiberAngle);
  SINEW_INFO_FIELD(fiberAngularVelocity);
  SINEW_INFO_FIELD(fiberPassiveTorqueAngleMultiplier);
  SINEW_INFO_FIELD(DfiberPassiveTorqueAngleMultiplier_DblendingVariable);
  SINEW_INFO_FIELD(DfiberPassiveTorqueAngleMultiplier_DangleOffset);
  SINEW_INFO_FIELD(fiberActiveTorqueAngleMultiplier);
  SINEW_INFO_FIELD(DfiberActiveTorqueAngleMultiplier_DblendingVariable);
  SINEW_INFO_FIELD(fiberTorqueAngularVelocityMultiplier);
  SINEW_INFO_FIELD(DfiberTorqueAngularVelocityMultiplier_DblendingVariable);
  SINEW_INFO_FIELD(activation);
  SINEW_INFO_FIELD(fiberActiveTorque);
  SINEW_INFO_FIELD(fiberPassiveTorque);
  SINEW_INFO_FIELD(fiberPassiveElasticTorque);
  SINEW_INFO_FIELD(fiberDampingTorque);
  SINEW_INFO_FIELD(fiberNormDampingTorque);
  SINEW_INFO_FIELD(fiberTorque);
  SINEW_INFO_FIELD(jointTorque);
  SINEW_INFO_FIELD(fiberStiffness);
  SINEW_INFO_FIELD(jointStiffness);
  SINEW_INFO_FIELD(fiberActivePower);
  SINEW_INFO_FIELD(fiberPassivePower);
  SINEW_INFO_FIELD(fiberPower);
  SINEW_INFO_FIELD(jointPower);
  SINEW_INFO_FIELD(DjointTorque_Dactivation);
  SINEW_INFO_FIELD(DjointTorque_DjointAngle);
  SINEW_INFO_FIELD(DjointTorque_DjointAngularVelocity);
  SINEW_INFO_FIELD(DjointTorque_DactiveTorqueAngleBlendingVariable);
  SINEW_INFO_FIELD(DjointTorque_DpassiveTorqueAngleBlendingVariable);
  SINEW_INFO_FIELD(DjointTorque_DtorqueAngularVelocityBlendingVariable);
  SINEW_INFO_FIELD(DjointTorque_DmaximumIsometricTorque);
  SINEW_INFO_FIELD(DjointTorque_DpassiveTorqueAngleCurveAngleOffset);
  SINEW_INFO_FIELD(DjointTorque_DactiveTorqueAngleAngleScaling);
  SINEW_INFO_FIELD(DjointTorque_DmaximumAngularVelocity);
#undef SINEW_INFO_FIELD
  info.def_property_readonly("fittingInfo", [](const I& i) { return toArray1(i.fittingInfo); });

  using P = M::TorqueMuscleParameterFittingData;
  py::class_<P>(m, "TorqueMuscleParameterFittingData",
                "Parameters found by fitting a muscle to data (see setFittedParameters).")
      .def(py::init<>())
      .def_readwrite("indexAtMaximumActivation", &P::indexAtMaximumActivation)
      .def_readwrite("indexAtMinimumActivation", &P::indexAtMinimumActivation)
      .def_readwrite("indexAtMaxPassiveTorqueAngleMultiplier",
                     &P::indexAtMaxPassiveTorqueAngleMultiplier)
      .def_readwrite("isTorqueMuscleActive", &P::isTorqueMuscleActive)
      .def_readwrite("activeTorqueAngleBlendingVariable", &P::activeTorqueAngleBlendingVariable)
      .def_readwrite("passiveTorqueAngleBlendingVariable", &P::passiveTorqueAngleBlendingVariable)
      .def_readwrite("torqueVelocityBlendingVariable", &P::torqueVelocityBlendingVariable)
      .def_readwrite("passiveTorqueAngleCurveOffset", &P::passiveTorqueAngleCurveOffset)
      .def_readwrite("maximumActiveIsometricTorque", &P::maximumActiveIsometricTorque)
      .def_readwrite("maximumAngularVelocity", &P::maximumAngularVelocity)
      .def_readwrite("activeTorqueAngleAngleScaling", &P::activeTorqueAngleAngleScaling)
      .def_readwrite("activeTorqueAngleAtOneNormTorque", &P::activeTorqueAngleAtOneNormTorque)
      .def_property_readonly("summaryDataAtMinimumActivation",
                             [](const P& p) {
                               return toArray1(Eigen::Map<const Eigen::Matrix<double, 9, 1>>(
                                   p.summaryDataAtMinimumActivation));
                             })
      .def_readwrite("fittingConverged", &P::fittingConverged);

  using T = M::Millard2016TorqueMuscle;
  py::class_<T> muscle(m, "Millard2016TorqueMuscle",
                       "Millard 2016 rigid-tendon muscle torque generator: tau = s_tau tau_iso "
                       "(a t_A t_V + t_P (1 - beta w)). Angles in rad, velocities in rad/s, "
                       "torques in N m.");
  muscle.def(py::init<>())
      .def(py::init([](M::DataSet::item data_set, const M::SubjectInformation& subject,
                       const py::object& joint_torque, double offset, double angle_sign,
                       double torque_sign, const std::string& name) {
             return T(data_set, subject, py::int_(joint_torque).cast<int>(), offset, angle_sign,
                      torque_sign, name);
           }),
           py::arg("dataSet"), py::arg("subjectInfo"), py::arg("jointTorque"),
           py::arg("jointAngleOffsetRelativeToDoxygenFigures"),
           py::arg("signOfJointAngleRelativeToDoxygenFigures"),
           py::arg("signOfJointTorqueToDoxygenFigures"), py::arg("name"),
           "A muscle from a dataset row (jointTorque: a JointTorqueSet, Gymnast or Anderson2007 "
           "value); the offset (rad) and the signs (+-1) map the model's joint angle and torque "
           "onto the dataset's conventions.")
      .def("calcJointTorque", &T::calcJointTorque, py::arg("jointAngle"),
           py::arg("jointAngularVelocity"), py::arg("activation"),
           "Joint torque (N m) at joint angle (rad), angular velocity (rad/s) and activation.")
      .def(
          "calcActivation",
          [](const T& t, double angle, double velocity, double torque, const py::object& summary) {
            return filled<S>(summary, [&](S& s) { t.calcActivation(angle, velocity, torque, s); });
          },
          py::arg("jointAngle"), py::arg("jointAngularVelocity"), py::arg("jointTorque"),
          py::arg("summary") = py::none(),
          "TorqueMuscleSummary with the activation that produces jointTorque (not clamped).")
      .def("calcMaximumActiveIsometricTorqueScalingFactor",
           &T::calcMaximumActiveIsometricTorqueScalingFactor, py::arg("jointAngle"),
           py::arg("jointAngularVelocity"), py::arg("activation"), py::arg("jointTorque"))
      .def(
          "calcTorqueMuscleInfo",
          [](const T& t, double angle, double velocity, double activation,
             const py::object& target) {
            return filled<I>(target,
                             [&](I& i) { t.calcTorqueMuscleInfo(angle, velocity, activation, i); });
          },
          py::arg("jointAngle"), py::arg("jointAngularVelocity"), py::arg("activation"),
          py::arg("info") = py::none(), "TorqueMuscleInfo with every first derivative.")
      .def("getJointTorqueSign", &T::getJointTorqueSign)
      .def("getJointAngleSign", &T::getJointAngleSign)
      .def("getJointAngleOffset", &T::getJointAngleOffset)
      .def("getMaximumActiveIsometricTorque", &T::getMaximumActiveIsometricTorque)
      .def("getJointAngleAtMaximumActiveIsometricTorque",
           &T::getJointAngleAtMaximumActiveIsometricTorque)
      .def("getActiveTorqueAngleCurveWidth", &T::getActiveTorqueAngleCurveWidth)
      .def("getJointAngleAtOneNormalizedPassiveIsometricTorque",
           &T::getJointAngleAtOneNormalizedPassiveIsometricTorque)
      .def("getJointAngleAtSmallestNormalizedPassiveIsometricTorque",
           &T::getJointAngleAtSmallestNormalizedPassiveIsometricTorque)
      .def("getMaximumConcentricJointAngularVelocity", &T::getMaximumConcentricJointAngularVelocity)
      .def("getPassiveTorqueScale", &T::getPassiveTorqueScale)
      .def("getPassiveCurveAngleOffset", &T::getPassiveCurveAngleOffset)
      .def("getNormalizedDampingCoefficient", &T::getNormalizedDampingCoefficient)
      .def("setNormalizedDampingCoefficient", &T::setNormalizedDampingCoefficient, py::arg("beta"))
      .def("setPassiveTorqueScale", &T::setPassiveTorqueScale, py::arg("passiveTorqueScale"))
      .def("setPassiveCurveAngleOffset", &T::setPassiveCurveAngleOffset,
           py::arg("passiveCurveAngleOffset"))
      .def("getTorqueVelocityMultiplierAtHalfOmegaMax",
           &T::getTorqueVelocityMultiplierAtHalfOmegaMax)
      .def("setTorqueVelocityMultiplierAtHalfOmegaMax",
           &T::setTorqueVelocityMultiplierAtHalfOmegaMax, py::arg("tvAtHalfOmegaMax"))
      .def("fitPassiveTorqueScale", &T::fitPassiveTorqueScale, py::arg("jointAngle"),
           py::arg("passiveFiberTorque"),
           "Scales the passive curve so that the passive torque at jointAngle is "
           "passiveFiberTorque.")
      .def("fitPassiveCurveAngleOffset", &T::fitPassiveCurveAngleOffset, py::arg("jointAngle"),
           py::arg("passiveFiberTorque"),
           "Shifts the passive curve so that the passive torque at jointAngle is "
           "passiveFiberTorque.")
      .def("setMaximumActiveIsometricTorque", &T::setMaximumActiveIsometricTorque,
           py::arg("maxIsometricTorque"))
      .def("setMaximumConcentricJointAngularVelocity", &T::setMaximumConcentricJointAngularVelocity,
           py::arg("maxAngularVelocity"))
      .def(
          "getActiveTorqueAngleCurve",
          [](const T& t) { return Curve(t.getActiveTorqueAngleCurve()); }, "A copy of t_A.")
      .def(
          "getPassiveTorqueAngleCurve",
          [](const T& t) { return Curve(t.getPassiveTorqueAngleCurve()); }, "A copy of t_P.")
      .def(
          "getTorqueAngularVelocityCurve",
          [](const T& t) { return Curve(t.getTorqueAngularVelocityCurve()); }, "A copy of t_V.")
      .def("getActiveTorqueAngleCurveBlendingVariable",
           &T::getActiveTorqueAngleCurveBlendingVariable)
      .def("getPassiveTorqueAngleCurveBlendingVariable",
           &T::getPassiveTorqueAngleCurveBlendingVariable)
      .def("getTorqueAngularVelocityCurveBlendingVariable",
           &T::getTorqueAngularVelocityCurveBlendingVariable)
      .def("setActiveTorqueAngleCurveBlendingVariable",
           &T::setActiveTorqueAngleCurveBlendingVariable, py::arg("blendingVariable"))
      .def("setPassiveTorqueAngleCurveBlendingVariable",
           &T::setPassiveTorqueAngleCurveBlendingVariable, py::arg("blendingVariable"))
      .def("setTorqueAngularVelocityCurveBlendingVariable",
           &T::setTorqueAngularVelocityCurveBlendingVariable, py::arg("blendingVariable"))
      .def("getActiveTorqueAngleCurveAngleScaling", &T::getActiveTorqueAngleCurveAngleScaling)
      .def("setActiveTorqueAngleCurveAngleScaling", &T::setActiveTorqueAngleCurveAngleScaling,
           py::arg("angleScaling"))
      .def("setFittedParameters", &T::setFittedParameters, py::arg("fittedParameters"))
      .def("printJointTorqueProfileToFile", &T::printJointTorqueProfileToFile, py::arg("path"),
           py::arg("fileNameWithoutExtension"), py::arg("numberOfSamplePoints"),
           "Writes a torque-angle and a torque-velocity sweep as CSV files.")
      .def("getName", &T::getName)
      .def(
          "setName", [](T& t, std::string name) { t.setName(name); }, py::arg("name"))
      .def("getDataSet", &T::getDataSet)
      .def("getGender", &T::getGender)
      .def("getAgeGroup", &T::getAgeGroup)
      .def("getJointTorque", &T::getJointTorque)
      .def("getSubjectMass", &T::getSubjectMass, "kg.")
      .def("getSubjectHeight", &T::getSubjectHeight, "m.")
      .def("__repr__", [](T& t) { return "Millard2016TorqueMuscle('" + t.getName() + "')"; });

#ifdef RBDL_BUILD_ADDON_MUSCLE_FITTING
  using K = M::TorqueMuscleFittingToolkit;
  py::class_<K>(m, "TorqueMuscleFittingToolkit", "Fits a muscle to a subject's joint torques.")
      .def_static(
          "fitTorqueMuscleParameters",
          [](const T& t, const ArrayIn& angle, const ArrayIn& velocity, const ArrayIn& torque,
             double activation_ub, double tp_ub, const py::object& target, bool verbose) {
            const char* fn = "fitTorqueMuscleParameters";
            const VectorNd a = vectorIn(angle, {fn, "jointAngle"});
            const VectorNd v = vectorIn(velocity, {fn, "jointAngularVelocity"});
            const VectorNd tau = vectorIn(torque, {fn, "jointTorque"});
            return filled<P>(target, [&](P& p) {
              K::fitTorqueMuscleParameters(t, a, v, tau, activation_ub, tp_ub, p, verbose);
            });
          },
          py::arg("tqMcl"), py::arg("jointAngle"), py::arg("jointAngularVelocity"),
          py::arg("jointTorque"), py::arg("activationUpperBound"),
          py::arg("passiveTorqueAngleMultiplierUpperBound"),
          py::arg("parametersOfBestFit") = py::none(), py::arg("verbose") = false,
          "The smallest parameter changes with which the muscle produces every torque sample "
          "(rad, rad/s, N m) below activationUpperBound; apply with setFittedParameters.");
#endif
}
#endif

}  // namespace

void bindAddons(py::module_& m) {
#ifdef SINEW_PYTHON_URDFREADER
  bindUrdf(m);
#endif
#ifdef SINEW_PYTHON_MUSCLE
  bindGeometry(m);
  bindFactory(m);
  bindMuscle(m);
#endif
  m.attr("HAS_URDFREADER") = py::bool_(
#ifdef SINEW_PYTHON_URDFREADER
      true
#else
      false
#endif
  );
  m.attr("HAS_MUSCLE") = py::bool_(
#ifdef SINEW_PYTHON_MUSCLE
      true
#else
      false
#endif
  );
}

}  // namespace sinew_python
