#include "dlm/text/src/spelling.h"

#include <algorithm>
#include <vector>

#include "dlm/text/wordnet.h"

namespace s2t::dlm::text::detail {
namespace {

std::size_t spellingLimit(std::size_t length) {
  return length < 3 ? 0 : length < 6 ? 1 : 2;
}

bool wordNetKnowsCommonWord(const std::string& w) {
  const WordNet& wn = WordNet::instance();
  if (!wn.knows(w)) return false;
  int tagged = 0;
  for (int p = 1; p <= 4; ++p) tagged += wn.taggedCount(w, static_cast<PartOfSpeech>(p));
  return tagged > 0;
}

}  // namespace

// Early exit once every cell of a row exceeds `limit`: most targets are far from the word.
std::size_t editDistance(const std::string& a, const std::string& b, std::size_t limit) {
  const std::size_t n = a.size(), m = b.size();
  if ((n > m ? n - m : m - n) > limit) return limit + 1;
  std::vector<std::size_t> prev2(m + 1), prev(m + 1), cur(m + 1);
  for (std::size_t j = 0; j <= m; ++j) prev[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = i;
    std::size_t row_min = cur[0];
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        cur[j] = std::min(cur[j], prev2[j - 2] + 1);
      }
      row_min = std::min(row_min, cur[j]);
    }
    if (row_min > limit) return limit + 1;
    prev2.swap(prev);
    prev.swap(cur);
  }
  return prev[m];
}

std::optional<Mapping> correctSpelling(const std::string& w, const Vocabulary& vocabulary, bool use_wordnet) {
  std::size_t limit = spellingLimit(w.size());
  if (limit == 0 || (use_wordnet && wordNetKnowsCommonWord(w))) return std::nullopt;
  // A rare word WordNet knows ("tern", "smidge") is a typo only when one edit away.
  if (use_wordnet && WordNet::instance().knows(w)) limit = 1;
  const std::string* best = nullptr;
  std::size_t best_d = limit + 1;
  for (const auto& t : vocabulary.spellingTargets()) {
    const std::size_t d = editDistance(w, t, best_d - 1);
    if (d < best_d) {
      best_d = d;
      best = &t;
      if (d == 1) break;  // targets are ordered by priority: the first distance-1 hit wins
    }
  }
  if (best == nullptr || best_d > limit) return std::nullopt;
  return vocabulary.knownWord(*best, WordChange::Method::kSpelling, true);
}

}  // namespace s2t::dlm::text::detail
