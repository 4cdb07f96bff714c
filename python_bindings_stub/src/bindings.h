// The parts of the module `sinew`, one translation unit each (pybind11 with
// Eigen is heavy to compile), and helpers they share.
#ifndef SINEW_PYTHON_BINDINGS_H
#define SINEW_PYTHON_BINDINGS_H

#include "conversions.h"

namespace sinew_python {

/// Exceptions, spatial algebra, quaternions, math utilities, Body, Joint, Model.
void bindMathModel(py::module_& m);
/// Kinematics, dynamics, inverse kinematics and the Utils functions.
void bindAlgorithms(py::module_& m);
/// ConstraintSet and the constrained solvers.
void bindConstraints(py::module_& m);
/// URDF reader, geometry curves and Millard 2016 torque muscles (when built).
void bindAddons(py::module_& m);

/// Reads a fixed-size Eigen type (3- or 6-vector, 4-vector, 3x3 or 6x6 matrix).
template <typename Fixed>
Fixed fixedIn(const ArrayIn& in, Where where) {
  constexpr int rows = Fixed::RowsAtCompileTime, cols = Fixed::ColsAtCompileTime;
  if constexpr (rows == 3 && cols == 1) {
    return vector3In(in, where);
  } else if constexpr (rows == 6 && cols == 1) {
    return vector6In(in, where);
  } else if constexpr (rows == 4 && cols == 1) {
    return vector4In(in, where);
  } else if constexpr (rows == 3 && cols == 3) {
    return matrix3In(in, where);
  } else {
    static_assert(rows == 6 && cols == 6, "fixedIn: unsupported fixed size");
    return matrix6In(in, where);
  }
}

/// A fixed-size Eigen member of a bound class as a read-write property: reading
/// gives a numpy view of the member (writes to it change the object), assigning
/// copies an array-like of the right shape into it.
template <typename Class, typename Member, typename... Options>
void defFixedMember(py::class_<Class, Options...>& cls, const char* name, Member Class::*member,
                    const char* where_name, const char* doc) {
  cls.def_property(
      name,
      [member](py::object self) {
        Member& value = self.cast<Class&>().*member;
        if constexpr (Member::ColsAtCompileTime == 1)
          return vectorView(value.data(), Member::RowsAtCompileTime, self);
        else
          return matrixView(value.data(), Member::RowsAtCompileTime, Member::ColsAtCompileTime,
                            self);
      },
      [member, where_name](Class& object, const ArrayIn& value) {
        object.*member =
            fixedIn<Eigen::Matrix<double, Member::RowsAtCompileTime, Member::ColsAtCompileTime>>(
                value, Where{where_name, "value"});
      },
      doc);
}

}  // namespace sinew_python

#endif
