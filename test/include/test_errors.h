// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_TEST_ERRORS_H
#define CGAL_BOF_TEST_ERRORS_H

// Expectations on the errors of the library, shared by the stage tests.

#include <CGAL_bof/exceptions.h>

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

namespace bof_test {

// Expects `f()` to throw `Error` whose message contains every one of `parts`; returns the
// message ("" when nothing was thrown).
template <class Error, class F>
std::string expect_error(const F& f, std::initializer_list<const char*> parts)
{
  std::string message;
  EXPECT_THROW(
      {
        try
        {
          f();
        }
        catch(const Error& e)
        {
          message = e.what();
          throw;
        }
      },
      Error);
  for(const char* p : parts) EXPECT_NE(message.find(p), std::string::npos) << "\"" << p << "\" not in: " << message;
  return message;
}

// The same for CGAL_bof::Numerical_error and CGAL_bof::Invalid_input.
template <class F>
std::string expect_numerical_error(const F& f, std::initializer_list<const char*> parts)
{
  return expect_error<CGAL_bof::Numerical_error>(f, parts);
}
template <class F>
std::string expect_invalid_input(const F& f, std::initializer_list<const char*> parts)
{
  return expect_error<CGAL_bof::Invalid_input>(f, parts);
}

} // namespace bof_test

#endif // CGAL_BOF_TEST_ERRORS_H
