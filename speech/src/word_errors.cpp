#include "speech/word_errors.h"

#include <algorithm>
#include <sstream>

namespace s2t::speech {

void WordErrors::add(const WordErrors& o) {
  substitutions += o.substitutions;
  deletions += o.deletions;
  insertions += o.insertions;
  reference_words += o.reference_words;
}

WordErrors wordErrors(const std::vector<std::string>& said, const std::vector<std::string>& heard) {
  const std::size_t n = said.size(), m = heard.size();
  // cost[i][j]: edits turning said[0, i) into heard[0, j); the counts ride along with it.
  struct Cell {
    std::size_t cost = 0, sub = 0, del = 0, ins = 0;
  };
  std::vector<std::vector<Cell>> d(n + 1, std::vector<Cell>(m + 1));
  for (std::size_t i = 1; i <= n; ++i) d[i][0] = {i, 0, i, 0};
  for (std::size_t j = 1; j <= m; ++j) d[0][j] = {j, 0, 0, j};
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const bool same = said[i - 1] == heard[j - 1];
      Cell best = d[i - 1][j - 1];
      best.cost += same ? 0 : 1;
      best.sub += same ? 0 : 1;
      if (d[i - 1][j].cost + 1 < best.cost) best = d[i - 1][j], ++best.cost, ++best.del;
      if (d[i][j - 1].cost + 1 < best.cost) best = d[i][j - 1], ++best.cost, ++best.ins;
      d[i][j] = best;
    }
  }
  const Cell& c = d[n][m];
  return {c.sub, c.del, c.ins, n};
}

std::vector<std::string> splitWords(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace s2t::speech
