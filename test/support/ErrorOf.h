// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

// The bad-input tests' probe: what a loader says when it refuses its input.
#include <string>

namespace p2pvs::test
{

//! The message of the Error that f() throws, or "" when it returns; any other exception passes through.
template <class Error, class F> std::string errorOf(F &&f)
{
  try {
    f();
  } catch (const Error &e) {
    return e.what();
  }
  return "";
}

} // namespace p2pvs::test
