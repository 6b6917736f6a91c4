// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_ERROR_H
#define CGAL_POLYCUBE_CROSS_PARAM_ERROR_H

#include <stdexcept>
#include <string>

namespace CGAL {
/// Namespace of the Polycube_cross_param package.
namespace Polycube_cross_param {

/*!
\brief The kind of a failure, which is also the exit status of the package's programs.
*/
enum class Failure_kind : int {
  bad_input = 2,    ///< the input is invalid (a file, a mesh, a polycube, an option)
  method_failed = 3 ///< the input is valid but the method cannot succeed on it
};

/*!
\brief Base class of the exceptions thrown by the package.

Each stage derives its own exception from it and carries its own error code (an enumeration of
that stage); `kind()` tells whether the input was wrong or the method could not succeed.
*/
class Error : public std::runtime_error
{
public:
  /*!
  \brief constructs an error.
  \param kind whether the input was wrong or the method failed
  \param message a complete, human-readable message naming what is wrong and where
  */
  Error(Failure_kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}

  /// \return whether the input was wrong or the method failed.
  Failure_kind kind() const noexcept { return kind_; }

  /// \return the exit status a program reports for this error (2 or 3).
  int exit_status() const noexcept { return static_cast<int>(kind_); }

private:
  Failure_kind kind_;
};

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_ERROR_H
