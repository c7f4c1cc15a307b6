// The standardizer with its default options, built once per test program (WordNet and the
// spelling index are loaded once): for the tests that read commands as the product does.
// Const and thread-safe, as the Standardizer is.
#pragma once

#include "dlm/text/standardizer.h"

namespace s2t::dlm::text::test_support {

inline const Standardizer& standardizer() {
  static const Standardizer s;
  return s;
}

}  // namespace s2t::dlm::text::test_support
