// A pronunciation dictionary in CMU format ("word  F AO R W ER D", alternatives as "word(2)"),
// as PocketSphinx reads it.
//
// Contract
// - load() reads a CMU-format file (Debian's cmudict-en-us.dict, or a subset written by
//   writeSubset()); a missing file or a line without phones is a RecognizerError naming the
//   file and the line. Words are kept lower case.
// - pronunciations() lists a word's pronunciations in file order. composed() spells a word the
//   dictionary lacks as two words it has, the split with the longest shorter part winning
//   ("anticlockwise" = "anti" + "clockwise"), and joins their first pronunciations: compounds
//   are how a command corpus meets words a general dictionary lacks.
// - writeSubset() writes the entries of `words` (composed ones too) sorted, one pronunciation a
//   line, and returns the words it could not pronounce.
// - Immutable after load(): thread-safe to read.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace s2t::speech {

class PronunciationDictionary {
 public:
  static PronunciationDictionary load(const std::string& path);

  bool contains(const std::string& word) const { return entries_.count(word) != 0; }
  /// The word's pronunciations (phones separated by spaces); empty when it has none.
  const std::vector<std::string>& pronunciations(const std::string& word) const;
  /// A pronunciation for a word the dictionary lacks, from two words it has; empty when none.
  std::string composed(const std::string& word) const;
  std::size_t size() const { return entries_.size(); }
  /// Every word it pronounces.
  std::set<std::string> words() const;

  /// Writes `words` to `path` (see the contract); returns those without a pronunciation.
  std::vector<std::string> writeSubset(const std::string& path, const std::set<std::string>& words) const;

 private:
  std::map<std::string, std::vector<std::string>> entries_;
};

}  // namespace s2t::speech
