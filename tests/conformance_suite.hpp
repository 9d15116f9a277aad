#pragma once
// The optional external conformance suite (decided specs in calculus/, located errors in errors/), found at
// IINV_CONFORMANCE_DIR (a CMake cache variable). A clone of this repository alone does not have it: the tests
// that read it then skip and say where they looked.
#include <gtest/gtest.h>

#include <filesystem>

namespace iinv::conformance_suite {

inline std::filesystem::path dir() { return std::filesystem::path(IINV_CONFORMANCE_DIR); }
inline bool present() { return std::filesystem::is_directory(dir()); }

}  // namespace iinv::conformance_suite

#define IINV_SKIP_WITHOUT_CONFORMANCE()                                          \
  if (!::iinv::conformance_suite::present())                                     \
  GTEST_SKIP() << "no conformance suite at " << ::iinv::conformance_suite::dir() \
               << " (it lives outside the repository; set IINV_CONFORMANCE_DIR to test against one)"
