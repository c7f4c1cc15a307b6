// The standardizer with its default options, built once per test program (WordNet and the
// spelling index are loaded once): for the tests that read commands as the product does.
// Const and thread-safe, as the Standardizer is.
#pragma once

#include <gtest/gtest.h>

#include "dlm/text/standardizer.h"

namespace s2t::dlm::text::test_support {

inline const Standardizer& standardizer() {
  static const Standardizer s;
  return s;
}

/// Expects `said` to read as `meant` does (the same canonical text): a reading checked against
/// a plain wording of what the person meant, not against a canonical string typed by hand.
inline void expectSameReading(const char* said, const char* meant) {
  EXPECT_EQ(standardizer().standardize(said).text, standardizer().standardize(meant).text) << said;
}

}  // namespace s2t::dlm::text::test_support
