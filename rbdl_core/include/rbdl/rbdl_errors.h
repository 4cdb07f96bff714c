/// @file
/// RBDL 3.3's exception hierarchy. Every error the library raises is an
/// RBDLError; the subclasses tell what kind of input was wrong. Messages name
/// the function, the argument, and the expected and actual values.
#ifndef RBDL_ERRORS_H
#define RBDL_ERRORS_H

#include <exception>
#include <string>

#include "rbdl/rbdl_config.h"

namespace RigidBodyDynamics {
namespace Errors {

/// Base class of all errors raised by the library.
class RBDL_DLLAPI RBDLError : public std::exception {
 public:
  /// An error with the message text.
  explicit RBDLError(std::string text) : text(std::move(text)) {}
  /// The message.
  const char* what() const noexcept override { return text.c_str(); }

 protected:
  std::string text;  ///< The message.
};

/// A parameter has an invalid value (unknown id, non-finite number, ...).
class RBDL_DLLAPI RBDLInvalidParameterError : public RBDLError {
 public:
  /// An error with the message text.
  explicit RBDLInvalidParameterError(std::string text) : RBDLError(std::move(text)) {}
};

/// Sinew addition: a Data (or another per-model state) was not made for the
/// model it is used with: default-constructed, made for another model, or
/// made before the model gained bodies. Being an invalid parameter, it is
/// caught as an RBDLInvalidParameterError too.
class RBDL_DLLAPI RBDLDataMismatchError : public RBDLInvalidParameterError {
 public:
  /// An error with the message text.
  explicit RBDLDataMismatchError(std::string text) : RBDLInvalidParameterError(std::move(text)) {}
};

/// A vector or matrix argument has the wrong dimensions.
class RBDL_DLLAPI RBDLSizeMismatchError : public RBDLError {
 public:
  /// An error with the message text.
  explicit RBDLSizeMismatchError(std::string text) : RBDLError(std::move(text)) {}
};

/// The number of degrees of freedom does not match.
class RBDL_DLLAPI RBDLDofMismatchError : public RBDLError {
 public:
  /// An error with the message text.
  explicit RBDLDofMismatchError(std::string text) : RBDLError(std::move(text)) {}
};

/// The requested feature is not implemented for these arguments.
class RBDL_DLLAPI RBDLMissingImplementationError : public RBDLError {
 public:
  /// An error with the message text.
  explicit RBDLMissingImplementationError(std::string text) : RBDLError(std::move(text)) {}
};

/// A file cannot be opened or read.
class RBDL_DLLAPI RBDLInvalidFileError : public RBDLError {
 public:
  /// An error with the message text.
  explicit RBDLInvalidFileError(std::string text) : RBDLError(std::move(text)) {}
};

/// A file was read but its contents are invalid.
class RBDL_DLLAPI RBDLFileParseError : public RBDLError {
 public:
  /// An error with the message text.
  explicit RBDLFileParseError(std::string text) : RBDLError(std::move(text)) {}
};

}  // namespace Errors
}  // namespace RigidBodyDynamics

#endif
