#include "conversions.h"

#include <sstream>

namespace sinew_python {

namespace {

[[noreturn]] void throwShape(Where where, const std::string& expected, const py::array& array) {
  std::vector<py::ssize_t> shape(array.shape(), array.shape() + array.ndim());
  std::ostringstream msg;
  msg << where.function << ": argument " << where.argument << " has shape " << shapeString(shape)
      << ", expected " << expected;
  throw rbd::Errors::RBDLSizeMismatchError(msg.str());
}

std::string typeName(py::handle object) {
  return py::str(py::type::handle_of(object).attr("__name__")).cast<std::string>();
}

/// The input as a float64 array (converted from other real dtypes, any
/// layout); TypeError for anything that is not real numbers.
py::array_t<double> realArray(py::handle object, Where where) {
  if (object.is_none()) {
    std::ostringstream msg;
    msg << where.function << ": argument " << where.argument << " is None, expected an array";
    throw py::type_error(msg.str());
  }
  py::array array = py::array::ensure(object);
  if (!array) {
    PyErr_Clear();
    std::ostringstream msg;
    msg << where.function << ": argument " << where.argument << " (" << typeName(object)
        << ") is not an array of real numbers";
    throw py::type_error(msg.str());
  }
  const char kind = array.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    std::ostringstream msg;
    msg << where.function << ": argument " << where.argument
        << " must hold real numbers (float64), got dtype "
        << py::str(array.dtype()).cast<std::string>();
    throw py::type_error(msg.str());
  }
  return py::array_t<double>::ensure(array);
}

/// Reads a rows x cols block (any strides) of a float64 array into an Eigen matrix.
template <typename Matrix>
void readMatrix(const py::array_t<double>& array, Matrix& out) {
  auto view = array.unchecked<2>();
  for (py::ssize_t i = 0; i < view.shape(0); ++i)
    for (py::ssize_t j = 0; j < view.shape(1); ++j)
      out(i, j) = view(i, j);
}

template <typename Vector>
void readVector(const py::array_t<double>& array, Vector& out) {
  auto view = array.unchecked<1>();
  for (py::ssize_t i = 0; i < view.shape(0); ++i)
    out[i] = view(i);
}

template <int N, typename Vector>
Vector fixedVectorIn(const ArrayIn& in, Where where) {
  py::array_t<double> array = realArray(in.object, where);
  if (array.ndim() != 1 || array.shape(0) != N)
    throwShape(where, "(" + std::to_string(N) + ",)", array);
  Vector result;
  readVector(array, result);
  return result;
}

template <int N, typename Matrix>
Matrix fixedMatrixIn(const ArrayIn& in, Where where) {
  py::array_t<double> array = realArray(in.object, where);
  if (array.ndim() != 2 || array.shape(0) != N || array.shape(1) != N)
    throwShape(where, "(" + std::to_string(N) + ", " + std::to_string(N) + ")", array);
  Matrix result;
  readMatrix(array, result);
  return result;
}

template <int N, typename Vector>
std::vector<Vector> fixedRowsIn(const ArrayIn& in, Where where) {
  py::array_t<double> array = realArray(in.object, where);
  if (array.ndim() == 1 && array.shape(0) == 0) return {};
  if (array.ndim() != 2 || array.shape(1) != N)
    throwShape(where, "(k, " + std::to_string(N) + ")", array);
  auto view = array.unchecked<2>();
  std::vector<Vector> result(static_cast<size_t>(view.shape(0)));
  for (py::ssize_t i = 0; i < view.shape(0); ++i)
    for (py::ssize_t j = 0; j < N; ++j)
      result[static_cast<size_t>(i)][j] = view(i, j);
  return result;
}

/// The caller's output array, after the checks every output needs.
py::array outputArray(const ArrayOut& out, Where where, int ndim) {
  if (!py::isinstance<py::array>(out.object)) {
    std::ostringstream msg;
    msg << where.function << ": argument " << where.argument
        << " is written into and must be a numpy.ndarray of dtype float64, got "
        << typeName(out.object);
    throw py::type_error(msg.str());
  }
  py::array array = py::reinterpret_borrow<py::array>(out.object);
  if (!py::isinstance<py::array_t<double>>(array)) {  // dtype equivalent to float64
    std::ostringstream msg;
    msg << where.function << ": argument " << where.argument
        << " is written into and must have dtype float64, got "
        << py::str(array.dtype()).cast<std::string>();
    throw py::type_error(msg.str());
  }
  if (!array.writeable()) {
    std::ostringstream msg;
    msg << where.function << ": argument " << where.argument
        << " is written into but the array is read-only";
    throw py::value_error(msg.str());
  }
  const bool contiguous =
      (array.flags() & py::array::c_style) || (ndim == 2 && (array.flags() & py::array::f_style));
  if (!contiguous) {
    std::ostringstream msg;
    msg << where.function << ": argument " << where.argument
        << " is written into and must be contiguous (C or Fortran order), not a strided view";
    throw py::value_error(msg.str());
  }
  return array;
}

/// Map of a contiguous 2-D float64 array with its own strides.
Eigen::Map<rmath::MatrixNd, 0, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>> mapMatrix(
    const py::array& array) {
  const py::ssize_t item = static_cast<py::ssize_t>(sizeof(double));
  return Eigen::Map<rmath::MatrixNd, 0, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>>(
      static_cast<double*>(const_cast<void*>(array.data())), array.shape(0), array.shape(1),
      Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>(array.strides(1) / item,
                                                    array.strides(0) / item));
}

}  // namespace

std::string shapeString(const std::vector<py::ssize_t>& shape) {
  std::ostringstream text;
  text << "(";
  for (size_t i = 0; i < shape.size(); ++i)
    text << (i ? ", " : "") << shape[i];
  if (shape.size() == 1) text << ",";
  text << ")";
  return text.str();
}

rmath::VectorNd vectorIn(const ArrayIn& in, Where where) {
  py::array_t<double> array = realArray(in.object, where);
  if (array.ndim() != 1) throwShape(where, "(n,) (a vector)", array);
  rmath::VectorNd result(array.shape(0));
  readVector(array, result);
  return result;
}

rmath::Vector3d vector3In(const ArrayIn& in, Where where) {
  return fixedVectorIn<3, rmath::Vector3d>(in, where);
}
rmath::SpatialVector vector6In(const ArrayIn& in, Where where) {
  return fixedVectorIn<6, rmath::SpatialVector>(in, where);
}
rmath::Vector4d vector4In(const ArrayIn& in, Where where) {
  return fixedVectorIn<4, rmath::Vector4d>(in, where);
}
rmath::Matrix3d matrix3In(const ArrayIn& in, Where where) {
  return fixedMatrixIn<3, rmath::Matrix3d>(in, where);
}
rmath::SpatialMatrix matrix6In(const ArrayIn& in, Where where) {
  return fixedMatrixIn<6, rmath::SpatialMatrix>(in, where);
}

rmath::MatrixNd matrixIn(const ArrayIn& in, Where where) {
  py::array_t<double> array = realArray(in.object, where);
  if (array.ndim() != 2) throwShape(where, "(rows, cols) (a matrix)", array);
  rmath::MatrixNd result(array.shape(0), array.shape(1));
  readMatrix(array, result);
  return result;
}

rmath::Quaternion quaternionIn(py::handle in, Where where) {
  if (py::isinstance<rmath::Quaternion>(in)) return in.cast<rmath::Quaternion>();
  return rmath::Quaternion(vector4In(ArrayIn{py::reinterpret_borrow<py::object>(in)}, where));
}

std::vector<rmath::Vector3d> vector3ListIn(const ArrayIn& in, Where where) {
  return fixedRowsIn<3, rmath::Vector3d>(in, where);
}
std::vector<rmath::SpatialVector> vector6ListIn(const ArrayIn& in, Where where) {
  return fixedRowsIn<6, rmath::SpatialVector>(in, where);
}

ExternalForces externalForcesIn(const ArrayIn& in, Where where) {
  ExternalForces result;
  if (in.isNone()) return result;
  result.forces = vector6ListIn(in, where);
  result.given = true;
  return result;
}

VectorOut::VectorOut(const ArrayOut& out, Where where, Eigen::Index expected_size,
                     const char* expected_what)
    : array_(outputArray(out, where, 1)), where_(where) {
  if (array_.ndim() != 1 || array_.shape(0) != expected_size)
    throwShape(where, "(" + std::to_string(expected_size) + ",) (" + expected_what + ")", array_);
  value =
      Eigen::Map<const rmath::VectorNd>(static_cast<const double*>(array_.data()), array_.shape(0));
}

void VectorOut::store() const {
  if (value.size() != array_.shape(0)) throwShape(where_, std::to_string(value.size()), array_);
  Eigen::Map<rmath::VectorNd>(static_cast<double*>(const_cast<void*>(array_.data())),
                              array_.shape(0)) = value;
}

MatrixOut::MatrixOut(const ArrayOut& out, Where where, Eigen::Index expected_rows,
                     Eigen::Index expected_cols, const char* expected_what)
    : array_(outputArray(out, where, 2)), where_(where) {
  if (array_.ndim() != 2 || array_.shape(0) != expected_rows || array_.shape(1) != expected_cols)
    throwShape(where,
               "(" + std::to_string(expected_rows) + ", " + std::to_string(expected_cols) + ") (" +
                   expected_what + ")",
               array_);
  value = mapMatrix(array_);
}

void MatrixOut::store() const {
  if (value.rows() != array_.shape(0) || value.cols() != array_.shape(1))
    throwShape(where_,
               "(" + std::to_string(value.rows()) + ", " + std::to_string(value.cols()) + ")",
               array_);
  mapMatrix(array_) = value;
}

py::array viewOf(double* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
                 py::handle owner) {
  return py::array(py::dtype::of<double>(), std::move(shape), std::move(strides), data, owner);
}

}  // namespace sinew_python
