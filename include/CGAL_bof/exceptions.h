// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_EXCEPTIONS_H
#define CGAL_BOF_EXCEPTIONS_H

/// \file exceptions.h
/// The exceptions thrown by CGAL_bof. Every stage reports bad input with an exception whose
/// message names the input (a file name when there is one) and the reason; nothing in the library
/// aborts, asserts on user input, or returns a silently wrong answer.

#include <stdexcept>
#include <string>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofSupport
/// Bad input: unreadable or malformed file, empty mesh, non-finite coordinates, a mesh that is too
/// small or degenerate for the stage, an inconsistent parameter. `what()` is
/// `"<source>: <reason>"`; `source()` is the file name (or a description such as `"mesh"`) and
/// `reason()` the explanation alone.
class Invalid_input : public std::runtime_error
{
public:
  /// Creates the error for `source` (a file name or a description of the input) and `reason`.
  Invalid_input(const std::string& source, const std::string& reason)
    : std::runtime_error(source.empty() ? reason : source + ": " + reason), m_source(source), m_reason(reason)
  {}
  /// The file name or description of the input.
  const std::string& source() const { return m_source; }
  /// The reason alone.
  const std::string& reason() const { return m_reason; }

private:
  std::string m_source;
  std::string m_reason;
};

/// \ingroup PkgCGAL_bofSupport
/// A numerical method did not succeed (an eigensolver that did not converge after its retries,
/// a factorisation that failed, a non-finite value produced inside a stage).
class Numerical_error : public std::runtime_error
{
public:
  /// Creates the error with a message that says what failed and why.
  explicit Numerical_error(const std::string& what) : std::runtime_error(what) {}
};

} // namespace CGAL_bof

#endif // CGAL_BOF_EXCEPTIONS_H
