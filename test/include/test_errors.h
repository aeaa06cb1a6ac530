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

// Expects `f()` to throw CGAL_bof::Numerical_error whose message contains every one of `parts`;
// returns the message ("" when nothing was thrown).
template <class F>
std::string expect_numerical_error(const F& f, std::initializer_list<const char*> parts)
{
  std::string message;
  EXPECT_THROW(
      {
        try
        {
          f();
        }
        catch(const CGAL_bof::Numerical_error& e)
        {
          message = e.what();
          throw;
        }
      },
      CGAL_bof::Numerical_error);
  for(const char* p : parts) EXPECT_NE(message.find(p), std::string::npos) << "\"" << p << "\" not in: " << message;
  return message;
}

} // namespace bof_test

#endif // CGAL_BOF_TEST_ERRORS_H
