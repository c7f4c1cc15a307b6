#include "dlm/text/wordnet.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <mutex>
#include <unordered_map>
#include <unordered_set>

// wn.h declares its global variables outside its own extern "C" block, and defines short macros
// (NOUN, VERB, ...). Give everything C linkage and keep the header out of our public headers.
extern "C" {
#include <wn.h>
}

namespace s2t::dlm::text {
namespace {

// Cache entries beyond this are dropped wholesale: simple and keeps memory bounded on
// adversarial input (every distinct garbage word would otherwise stay forever).
constexpr std::size_t kMaxCacheEntries = 200000;

bool isWordChar(char c) {
  return std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == ' ' ||
         c == '_' || c == '\'' || c == '.' || c == '-';
}

// Lower-case, spaces to underscores; nullopt for what must not reach the C library.
std::optional<std::string> toWordNetForm(const std::string& word) {
  if (word.empty() || word.size() > WordNet::kMaxWordLength) return std::nullopt;
  std::string out;
  out.reserve(word.size());
  for (char c : word) {
    char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!isWordChar(lower)) return std::nullopt;
    out.push_back(lower == ' ' ? '_' : lower);
  }
  return out;
}

// WordNet writes "advance(a)" for adjective markers and "_" between parts, sometimes capitals.
std::string fromWordNetForm(const char* raw) {
  std::string out;
  for (const char* p = raw; *p != '\0' && *p != '('; ++p) {
    out.push_back(*p == '_' ? ' ' : static_cast<char>(std::tolower(static_cast<unsigned char>(*p))));
  }
  return out;
}

void appendUnique(std::vector<std::string>& out, std::unordered_set<std::string>& seen, const std::string& word) {
  if (!word.empty() && seen.insert(word).second) out.push_back(word);
}

std::vector<std::string> synsetWords(SynsetPtr synset) {
  std::vector<std::string> words;
  std::unordered_set<std::string> seen;
  for (int i = 0; i < synset->wcount; ++i) appendUnique(words, seen, fromWordNetForm(synset->words[i]));
  return words;
}

// Breadth-first over the recursive hypernym tree that findtheinfo_ds(-HYPERPTR) builds: the
// words and the synsets of each level.
void hypernymLevels(SynsetPtr first, int pos, WordSense& sense) {
  std::vector<SynsetPtr> frontier;
  for (SynsetPtr h = first; h != nullptr; h = h->nextss) frontier.push_back(h);
  while (!frontier.empty() && sense.hypernyms.size() < WordNet::kMaxHypernymDepth) {
    std::vector<std::string> words;
    std::vector<SynsetId> ids;
    std::unordered_set<std::string> seen;
    std::vector<SynsetPtr> next;
    for (SynsetPtr h : frontier) {
      for (const auto& w : synsetWords(h)) appendUnique(words, seen, w);
      ids.push_back({pos, h->hereiam});
      for (SynsetPtr c = h->ptrlist; c != nullptr; c = c->nextss) next.push_back(c);
    }
    sense.hypernyms.push_back(std::move(words));
    sense.hypernym_ids.push_back(std::move(ids));
    frontier.swap(next);
  }
}

// "(walk leisurely; \"example\")" -> "walk leisurely".
std::string definitionOf(const char* defn) {
  std::string out;
  if (defn == nullptr) return out;
  const char* p = defn;
  if (*p == '(') ++p;
  for (; *p != '\0' && *p != ';' && *p != '"'; ++p)
    out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(*p))));
  while (!out.empty() && (out.back() == ' ' || out.back() == ')')) out.pop_back();
  return out;
}

// Similar-to, also-see and pertainym pointers of a synset; a lexical pointer (pfrm != 0) only
// when it leaves the word that was looked up.
std::vector<SynsetId> relatedSynsets(SynsetPtr s) {
  std::vector<SynsetId> out;
  for (int i = 0; i < s->ptrcount; ++i) {
    const int type = s->ptrtyp[i];
    if (type != SIMPTR && type != SEEALSOPTR && type != PERTPTR) continue;
    if (s->pfrm[i] != 0 && s->pfrm[i] != s->whichword) continue;
    const SynsetId id{s->ppos[i] == SATELLITE ? ADJ : s->ppos[i], s->ptroff[i]};
    if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
  }
  return out;
}

}  // namespace

struct WordNet::Impl {
  mutable std::mutex mutex;  // guards the C library and both caches
  bool available = false;
  mutable std::unordered_map<std::string, std::vector<std::string>> base_cache;
  mutable std::unordered_map<std::string, std::vector<WordSense>> sense_cache;

  static std::string key(const std::string& wn_word, PartOfSpeech pos) {
    return std::to_string(static_cast<int>(pos)) + wn_word;
  }

  template <typename Map>
  static void bound(Map& map) {
    if (map.size() >= kMaxCacheEntries) map.clear();
  }

  // Callers hold `mutex`.
  std::vector<std::string> baseFormsLocked(const std::string& wn_word, PartOfSpeech pos) const {
    const std::string k = key(wn_word, pos);
    if (auto it = base_cache.find(k); it != base_cache.end()) return it->second;
    std::vector<std::string> forms;
    std::unordered_set<std::string> seen;
    if (available) {
      const int p = static_cast<int>(pos);
      std::array<char, kMaxWordLength + 1> buffer{};
      std::copy(wn_word.begin(), wn_word.end(), buffer.begin());
      if (in_wn(buffer.data(), p) != 0) appendUnique(forms, seen, fromWordNetForm(wn_word.c_str()));
      // morphstr returns the next base form on each call with nullptr (static state inside).
      for (char* form = morphstr(buffer.data(), p); form != nullptr; form = morphstr(nullptr, p)) {
        appendUnique(forms, seen, fromWordNetForm(form));
      }
    }
    bound(base_cache);
    base_cache.emplace(k, forms);
    return forms;
  }

  std::vector<WordSense> sensesLocked(const std::string& wn_word, PartOfSpeech pos) const {
    const std::string k = key(wn_word, pos);
    if (auto it = sense_cache.find(k); it != sense_cache.end()) return it->second;
    std::vector<WordSense> result;
    const auto forms = baseFormsLocked(wn_word, pos);
    if (!forms.empty()) {
      std::string base = *toWordNetForm(forms.front());
      std::array<char, kMaxWordLength + 1> buffer{};
      std::copy(base.begin(), base.end(), buffer.begin());
      SynsetPtr list = findtheinfo_ds(buffer.data(), static_cast<int>(pos), -HYPERPTR, ALLSENSES);
      IndexPtr index = index_lookup(buffer.data(), static_cast<int>(pos));
      int number = 0;
      for (SynsetPtr s = list; s != nullptr; s = s->nextss) {
        WordSense sense;
        ++number;
        if (index != nullptr && number <= index->off_cnt) sense.tagged = GetTagcnt(index, number);
        sense.synonyms = synsetWords(s);
        sense.id = {static_cast<int>(pos), s->hereiam};
        sense.lexicographer_file = s->fnum;
        sense.gloss = definitionOf(s->defn);
        sense.related = relatedSynsets(s);
        hypernymLevels(s->ptrlist, static_cast<int>(pos), sense);
        result.push_back(std::move(sense));
      }
      if (index != nullptr) free_index(index);
      if (list != nullptr) free_syns(list);
    }
    bound(sense_cache);
    sense_cache.emplace(k, result);
    return result;
  }
};

WordNet::WordNet() : impl_(std::make_unique<Impl>()) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->available = (wninit() == 0);
}

WordNet::~WordNet() = default;

const WordNet& WordNet::instance() {
  static const WordNet wordnet;  // C++11 guarantees one thread-safe initialisation
  return wordnet;
}

bool WordNet::available() const {
  return impl_->available;
}

std::string WordNet::describe() const {
  return impl_->available ? "WordNet database open"
                          : "WordNet database not found (set WNSEARCHDIR or install wordnet-base)";
}

bool WordNet::contains(const std::string& word, PartOfSpeech pos) const {
  const auto wn_word = toWordNetForm(word);
  if (!wn_word || !impl_->available) return false;
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::array<char, kMaxWordLength + 1> buffer{};
  std::copy(wn_word->begin(), wn_word->end(), buffer.begin());
  return in_wn(buffer.data(), static_cast<int>(pos)) != 0;
}

bool WordNet::knows(const std::string& word) const {
  for (int p = 1; p <= 4; ++p) {
    if (!baseForms(word, static_cast<PartOfSpeech>(p)).empty()) return true;
  }
  return false;
}

std::vector<std::string> WordNet::baseForms(const std::string& word, PartOfSpeech pos) const {
  const auto wn_word = toWordNetForm(word);
  if (!wn_word) return {};
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->baseFormsLocked(*wn_word, pos);
}

std::string WordNet::lemma(const std::string& word, PartOfSpeech pos) const {
  const auto forms = baseForms(word, pos);
  return forms.empty() ? word : forms.front();
}

std::vector<WordSense> WordNet::senses(const std::string& word, PartOfSpeech pos, std::size_t max_senses) const {
  const auto wn_word = toWordNetForm(word);
  if (!wn_word) return {};
  std::vector<WordSense> all;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    all = impl_->sensesLocked(*wn_word, pos);
  }
  if (max_senses != 0 && all.size() > max_senses) all.resize(max_senses);
  return all;
}

std::vector<std::string> WordNet::synonyms(const std::string& word, PartOfSpeech pos, std::size_t max_senses) const {
  std::vector<std::string> out;
  std::unordered_set<std::string> seen;
  const std::string self = lemma(word, pos);
  seen.insert(self);
  seen.insert(word);
  for (const auto& sense : senses(word, pos, max_senses)) {
    for (const auto& w : sense.synonyms) appendUnique(out, seen, w);
  }
  return out;
}

std::vector<std::string> WordNet::hypernyms(const std::string& word, PartOfSpeech pos, std::size_t depth,
                                            std::size_t max_senses) const {
  std::vector<std::string> out;
  std::unordered_set<std::string> seen;
  const auto all = senses(word, pos, max_senses);
  for (std::size_t d = 0; d < depth; ++d) {
    for (const auto& sense : all) {
      if (d < sense.hypernyms.size()) {
        for (const auto& w : sense.hypernyms[d]) appendUnique(out, seen, w);
      }
    }
  }
  return out;
}

int WordNet::taggedCount(const std::string& word, PartOfSpeech pos) const {
  const auto forms = baseForms(word, pos);
  if (forms.empty()) return 0;
  const auto wn_word = toWordNetForm(forms.front());
  if (!wn_word) return 0;
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::array<char, kMaxWordLength + 1> buffer{};
  std::copy(wn_word->begin(), wn_word->end(), buffer.begin());
  IndexPtr index = index_lookup(buffer.data(), static_cast<int>(pos));
  if (index == nullptr) return 0;
  const int count = index->tagged_cnt;
  free_index(index);
  return count;
}

std::optional<WordRelation> WordNet::relate(const std::string& word,
                                            const std::function<bool(const std::string&)>& is_known,
                                            const RelateOptions& options) const {
  for (PartOfSpeech pos : options.order) {
    const auto all = senses(word, pos, options.max_senses);
    for (std::size_t s = 0; s < all.size(); ++s) {
      for (const auto& w : all[s].synonyms) {
        if (w != word && is_known(w)) return WordRelation{w, WordRelation::Kind::kSynonym, pos, s, 0};
      }
    }
    if (pos == PartOfSpeech::kNoun) continue;
    for (std::size_t d = 0; d < options.hypernym_depth; ++d) {
      for (std::size_t s = 0; s < all.size(); ++s) {
        if (d >= all[s].hypernyms.size()) continue;
        for (const auto& w : all[s].hypernyms[d]) {
          if (is_known(w)) return WordRelation{w, WordRelation::Kind::kHypernym, pos, s, d + 1};
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace s2t::dlm::text
