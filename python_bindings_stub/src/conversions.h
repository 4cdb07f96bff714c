// Conversions between numpy arrays and the library's Eigen types, with the
// argument checks of the Python module.
//
// Inputs (ArrayIn) accept any array-like of real numbers (numpy arrays of any
// real dtype and layout, lists, tuples); they are read straight from the
// array's memory into the C++ argument. Outputs of the RBDL-style functions
// (ArrayOut) must be writable, contiguous float64 numpy arrays of the expected
// shape: the function writes its result into that array. Wrong dtypes raise
// TypeError, wrong shapes sinew.RBDLSizeMismatchError (a ValueError) naming the
// function, the argument and the expected shape.
#ifndef SINEW_PYTHON_CONVERSIONS_H
#define SINEW_PYTHON_CONVERSIONS_H

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include <rbdl/rbdl.h>

namespace sinew_python {

namespace py = pybind11;
namespace rbd = RigidBodyDynamics;
namespace rmath = RigidBodyDynamics::Math;

/// An input argument: any array-like of real numbers.
struct ArrayIn {
  py::object object;
  bool isNone() const { return object.is_none(); }
};

/// An output argument: a writable, contiguous float64 numpy array.
struct ArrayOut {
  py::object object;
  bool isNone() const { return object.is_none(); }
};

/// Where an argument is used, for error messages: "ForwardDynamics: argument QDot ...".
struct Where {
  const char* function;
  const char* argument;
};

// ------------------------------------------------------------------ inputs

rmath::VectorNd vectorIn(const ArrayIn& in, Where where);
rmath::Vector3d vector3In(const ArrayIn& in, Where where);
rmath::SpatialVector vector6In(const ArrayIn& in, Where where);
rmath::Vector4d vector4In(const ArrayIn& in, Where where);
rmath::Matrix3d matrix3In(const ArrayIn& in, Where where);
rmath::SpatialMatrix matrix6In(const ArrayIn& in, Where where);
rmath::MatrixNd matrixIn(const ArrayIn& in, Where where);
/// A Quaternion object or any array-like (x, y, z, w).
rmath::Quaternion quaternionIn(py::handle in, Where where);
/// k x 3 array (or sequence of 3-vectors).
std::vector<rmath::Vector3d> vector3ListIn(const ArrayIn& in, Where where);
/// k x 6 array (or sequence of 6-vectors).
std::vector<rmath::SpatialVector> vector6ListIn(const ArrayIn& in, Where where);
/// External forces: None or one spatial force [moment; force] per body
/// (model.mBodies.size() x 6, base coordinates at the base origin).
struct ExternalForces {
  std::vector<rmath::SpatialVector> forces;
  bool given = false;
  std::vector<rmath::SpatialVector>* pointer() { return given ? &forces : nullptr; }
};
ExternalForces externalForcesIn(const ArrayIn& in, Where where);

// ----------------------------------------------------------------- outputs

/// The caller's float64 vector: copied in (so in/out arguments keep their
/// meaning), passed to the library as a VectorNd, and written back by store().
class VectorOut {
 public:
  /// Checks dtype, writability, contiguity and the shape (expected_size,);
  /// `expected_what` names the size in the message (e.g. "model.qdot_size").
  VectorOut(const ArrayOut& out, Where where, Eigen::Index expected_size,
            const char* expected_what);
  rmath::VectorNd value;
  /// Writes value into the caller's array.
  void store() const;

 private:
  py::array array_;
  Where where_;
};

/// The caller's float64 matrix (C or Fortran order), as VectorOut.
class MatrixOut {
 public:
  MatrixOut(const ArrayOut& out, Where where, Eigen::Index expected_rows,
            Eigen::Index expected_cols, const char* expected_what);
  rmath::MatrixNd value;
  void store() const;

 private:
  py::array array_;
  Where where_;
};

// ---------------------------------------------------------- new numpy arrays

/// A new 1-D float64 array holding v.
template <typename Derived>
py::array_t<double> toArray1(const Eigen::MatrixBase<Derived>& v) {
  py::array_t<double> result(static_cast<py::ssize_t>(v.size()));
  double* data = result.mutable_data();
  for (Eigen::Index i = 0; i < v.size(); ++i)
    data[i] = v(i);
  return result;
}

/// A new 2-D C-ordered float64 array holding m.
template <typename Derived>
py::array_t<double> toArray2(const Eigen::MatrixBase<Derived>& m) {
  py::array_t<double> result(
      {static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> map(
      result.mutable_data(), m.rows(), m.cols());
  map = m;
  return result;
}

/// k x 6 (or k x 3) array of a list of fixed-size vectors.
template <typename Vec>
py::array_t<double> toArrayRows(const std::vector<Vec>& rows, Eigen::Index width) {
  py::array_t<double> result(
      {static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(width)});
  double* data = result.mutable_data();
  for (size_t i = 0; i < rows.size(); ++i)
    for (Eigen::Index j = 0; j < width; ++j)
      data[i * width + j] = rows[i][j];
  return result;
}

/// k x 6 x 6 (or k x 3 x 3 ...) array of a list of fixed-size matrices.
template <typename Mat>
py::array_t<double> toArrayStack(const std::vector<Mat>& mats, Eigen::Index rows,
                                 Eigen::Index cols) {
  py::array_t<double> result({static_cast<py::ssize_t>(mats.size()), static_cast<py::ssize_t>(rows),
                              static_cast<py::ssize_t>(cols)});
  double* data = result.mutable_data();
  for (size_t k = 0; k < mats.size(); ++k)
    for (Eigen::Index i = 0; i < rows; ++i)
      for (Eigen::Index j = 0; j < cols; ++j)
        data[(k * rows + i) * cols + j] = mats[k](i, j);
  return result;
}

// -------------------------------------------------------------------- views

/// A writable numpy view of a fixed-size member of a bound object; `owner`
/// (the Python object) is kept alive by the view.
py::array viewOf(double* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
                 py::handle owner);
/// View of a column vector of n doubles.
inline py::array vectorView(double* data, py::ssize_t n, py::handle owner) {
  return viewOf(data, {n}, {static_cast<py::ssize_t>(sizeof(double))}, owner);
}
/// View of a column-major rows x cols matrix.
inline py::array matrixView(double* data, py::ssize_t rows, py::ssize_t cols, py::handle owner) {
  const py::ssize_t s = static_cast<py::ssize_t>(sizeof(double));
  return viewOf(data, {rows, cols}, {s, s * rows}, owner);
}

/// "(3,)", "(2, 7)": a shape as numpy prints it.
std::string shapeString(const std::vector<py::ssize_t>& shape);

}  // namespace sinew_python

namespace pybind11 {
namespace detail {

// ArrayIn / ArrayOut accept every object: the checks happen in the
// conversion functions above, which know the function and argument names.
template <>
struct type_caster<sinew_python::ArrayIn> {
  PYBIND11_TYPE_CASTER(sinew_python::ArrayIn, const_name("numpy.ndarray"));
  bool load(handle src, bool) {
    value.object = reinterpret_borrow<object>(src);
    return true;
  }
  static handle cast(const sinew_python::ArrayIn& in, return_value_policy, handle) {
    return in.object.inc_ref();
  }
};

template <>
struct type_caster<sinew_python::ArrayOut> {
  PYBIND11_TYPE_CASTER(sinew_python::ArrayOut, const_name("numpy.ndarray[float64, writable]"));
  bool load(handle src, bool) {
    value.object = reinterpret_borrow<object>(src);
    return true;
  }
  static handle cast(const sinew_python::ArrayOut& out, return_value_policy, handle) {
    return out.object.inc_ref();
  }
};

}  // namespace detail
}  // namespace pybind11

#endif
