#include "dlm/text/src/rewrites.h"

#include "dlm/text/spoken_numbers.h"

namespace s2t::dlm::text::detail {

Words applyRewrites(const Words& words, const std::vector<Rewrite>& rewrites) {
  Words out;
  out.reserve(words.size());
  for (std::size_t i = 0; i < words.size();) {
    const Rewrite* hit = nullptr;
    for (const auto& r : rewrites) {
      if (matchesAt(words, i, r.from) && (hit == nullptr || r.from.size() > hit->from.size())) hit = &r;
    }
    if (hit == nullptr) {
      out.push_back(words[i++]);
      continue;
    }
    out.insert(out.end(), hit->to.begin(), hit->to.end());
    i += hit->from.size();
  }
  return out;
}

Words cleanUp(const Words& words) {
  return applyRewrites(applyRewrites(words, fillerRewrites()), phraseRewrites());
}

Words collapseRepeats(const Words& w) {
  Words out;
  for (const auto& x : w) {
    if (out.empty() || x != out.back() || readDigits(x) || numberWord(x) != nullptr) out.push_back(x);
  }
  return out;
}

}  // namespace s2t::dlm::text::detail
