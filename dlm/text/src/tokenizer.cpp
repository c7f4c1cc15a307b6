#include "dlm/text/tokenizer.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

namespace s2t::dlm::text {
namespace {

constexpr const char* kFormatName = "s2t-dlm-vocabulary";
constexpr const char* kSegmentWord = "then";  // joins segments in canonical text

template <typename F>
void forEachWord(const std::string& text, F&& f) {
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    if (end > start) f(text.substr(start, end - start));
    start = end + 1;
  }
}

bool isSpecialWord(const std::string& w) {
  return w == Standardizer::kNumberToken || w == kSegmentWord;
}

[[noreturn]] void fail(const std::string& origin, const std::string& what) {
  throw TokenizerError(origin, what);
}

}  // namespace

const std::vector<std::string>& Tokenizer::specialTokens() {
  static const std::vector<std::string> t = {"[PAD]", "[UNK]", "[CLS]", "[SEP]", "[MASK]", "[NUM]"};
  return t;
}

Tokenizer::Tokenizer(std::vector<std::string> tokens, TokenizerOptions options)
    : tokens_(std::move(tokens)), options_(options) {
  for (std::size_t i = 0; i < tokens_.size(); ++i) ids_.emplace(tokens_[i], static_cast<std::int64_t>(i));
}

Tokenizer Tokenizer::build(const std::vector<std::string>& corpus, const TokenizerOptions& options) {
  if (options.max_length < 2) throw std::invalid_argument("Tokenizer: max_length must be >= 2");
  std::unordered_map<std::string, std::size_t> counts;
  for (const auto& text : corpus) {
    forEachWord(text, [&](const std::string& w) {
      if (!isSpecialWord(w)) ++counts[w];
    });
  }
  std::vector<std::pair<std::string, std::size_t>> sorted;
  for (const auto& [w, c] : counts) {
    if (c >= options.min_count) sorted.emplace_back(w, c);
  }
  // Count first, then the word itself: independent of hash order, so ids are reproducible.
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  });
  if (options.max_words != 0 && sorted.size() > options.max_words) sorted.resize(options.max_words);
  std::vector<std::string> tokens = specialTokens();
  for (const auto& [w, c] : sorted) tokens.push_back(w);
  return Tokenizer(std::move(tokens), options);
}

Tokenizer Tokenizer::build(const std::vector<StandardizedCommand>& corpus, const TokenizerOptions& options) {
  std::vector<std::string> texts;
  texts.reserve(corpus.size());
  for (const auto& c : corpus) {
    for (const auto& s : c.segments) texts.push_back(s);
  }
  return build(texts, options);
}

float Tokenizer::normalise(const NumericSlot& slot) const {
  double scale = options_.count_scale;
  if (slot.kind == QuantityKind::kDistance) scale = options_.distance_scale;
  if (slot.kind == QuantityKind::kAngle) scale = options_.angle_scale;
  const double v = slot.value / scale;
  return std::isfinite(v) ? static_cast<float>(v) : 0.0f;
}

void Tokenizer::appendWords(const std::string& text, std::vector<std::int64_t>& ids, std::vector<float>& numeric,
                            const std::vector<NumericSlot>& slots, std::size_t& next_slot) const {
  forEachWord(text, [&](const std::string& w) {
    if (w == Standardizer::kNumberToken) {
      ids.push_back(kNum);
      numeric.push_back(next_slot < slots.size() ? normalise(slots[next_slot]) : 0.0f);
      ++next_slot;
    } else if (w == kSegmentWord) {
      if (ids.back() != kSep) {
        ids.push_back(kSep);
        numeric.push_back(0.0f);
      }
    } else {
      ids.push_back(id(w));
      numeric.push_back(0.0f);
    }
  });
}

Encoding Tokenizer::finish(std::vector<std::int64_t> ids, std::vector<float> numeric) const {
  if (ids.back() != kSep) {
    ids.push_back(kSep);
    numeric.push_back(0.0f);
  }
  Encoding e;
  const std::size_t n = options_.max_length;
  if (ids.size() > n) {
    e.truncated = true;
    ids.resize(n);
    numeric.resize(n);
    ids.back() = kSep;  // the model always sees a closed sequence
    numeric.back() = 0.0f;
  }
  e.length = ids.size();
  e.attention.assign(n, 0);
  std::fill(e.attention.begin(), e.attention.begin() + static_cast<std::ptrdiff_t>(e.length), 1);
  ids.resize(n, kPad);
  numeric.resize(n, 0.0f);
  e.ids = std::move(ids);
  e.numeric = std::move(numeric);
  return e;
}

Encoding Tokenizer::encode(const StandardizedCommand& command) const {
  std::vector<std::int64_t> ids = {kCls};
  std::vector<float> numeric = {0.0f};
  std::size_t next_slot = 0;
  for (const auto& segment : command.segments) {
    appendWords(segment, ids, numeric, command.slots, next_slot);
    if (ids.back() != kSep) {
      ids.push_back(kSep);
      numeric.push_back(0.0f);
    }
  }
  return finish(std::move(ids), std::move(numeric));
}

Encoding Tokenizer::encode(const std::string& canonical_text, const std::vector<NumericSlot>& slots) const {
  std::vector<std::int64_t> ids = {kCls};
  std::vector<float> numeric = {0.0f};
  std::size_t next_slot = 0;
  appendWords(canonical_text, ids, numeric, slots, next_slot);
  return finish(std::move(ids), std::move(numeric));
}

std::vector<std::string> Tokenizer::decode(const std::vector<std::int64_t>& ids) const {
  std::vector<std::string> out;
  for (auto i : ids) {
    if (i != kPad) out.push_back(token(i));
  }
  return out;
}

std::int64_t Tokenizer::id(const std::string& token) const {
  auto it = ids_.find(token);
  return it == ids_.end() ? kUnk : it->second;
}

const std::string& Tokenizer::token(std::int64_t id) const {
  if (id < 0 || static_cast<std::size_t>(id) >= tokens_.size()) {
    throw std::out_of_range("Tokenizer::token: id " + std::to_string(id) + " outside the vocabulary");
  }
  return tokens_[static_cast<std::size_t>(id)];
}

std::vector<std::string> Tokenizer::words() const {
  return {tokens_.begin() + static_cast<std::ptrdiff_t>(specialTokens().size()), tokens_.end()};
}

std::string Tokenizer::serialize() const {
  nlohmann::json j;
  j["format"] = kFormatName;
  j["version"] = kFormatVersion;
  j["max_length"] = options_.max_length;
  j["min_count"] = options_.min_count;
  j["max_words"] = options_.max_words;
  j["numeric_scales"] = {
      {"distance_m", options_.distance_scale}, {"angle_rad", options_.angle_scale}, {"count", options_.count_scale}};
  j["tokens"] = tokens_;
  return j.dump(1) + "\n";
}

void Tokenizer::save(const std::string& path) const {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw TokenizerError(path, "cannot open for writing");
  out << serialize();
  if (!out.flush()) throw TokenizerError(path, "write failed");
}

Tokenizer Tokenizer::deserialize(const std::string& text, const std::string& origin) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    fail(origin, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object() || j.value("format", std::string()) != kFormatName) {
    fail(origin, std::string("not a vocabulary file (format must be \"") + kFormatName + "\")");
  }
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != kFormatVersion) {
    fail(origin, "unsupported version " + (j.contains("version") ? j["version"].dump() : std::string("(none)")) +
                     ", this build reads version " + std::to_string(kFormatVersion));
  }
  TokenizerOptions o;
  std::vector<std::string> tokens;
  try {
    o.max_length = j.at("max_length").get<std::size_t>();
    o.min_count = j.at("min_count").get<std::size_t>();
    o.max_words = j.at("max_words").get<std::size_t>();
    const auto& scales = j.at("numeric_scales");
    o.distance_scale = scales.at("distance_m").get<double>();
    o.angle_scale = scales.at("angle_rad").get<double>();
    o.count_scale = scales.at("count").get<double>();
    tokens = j.at("tokens").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    fail(origin, std::string("missing or mistyped field (") + e.what() + ")");
  }
  if (o.max_length < 2) fail(origin, "max_length must be >= 2");
  for (double s : {o.distance_scale, o.angle_scale, o.count_scale}) {
    if (!std::isfinite(s) || s <= 0.0) fail(origin, "numeric scales must be positive");
  }
  const auto& specials = specialTokens();
  if (tokens.size() < specials.size() || !std::equal(specials.begin(), specials.end(), tokens.begin())) {
    fail(origin, "the special tokens [PAD] [UNK] [CLS] [SEP] [MASK] [NUM] must come first, in order");
  }
  std::unordered_set<std::string> seen;
  for (const auto& t : tokens) {
    if (t.empty() || t.find(' ') != std::string::npos) fail(origin, "empty token or token with a space");
    if (!seen.insert(t).second) fail(origin, "duplicate token \"" + t + "\"");
  }
  return Tokenizer(std::move(tokens), o);
}

Tokenizer Tokenizer::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TokenizerError(path, "cannot open");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return deserialize(buffer.str(), path);
}

}  // namespace s2t::dlm::text
