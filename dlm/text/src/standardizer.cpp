#include "dlm/text/standardizer.h"

#include <utility>

#include "dlm/text/src/lexicon.h"
#include "dlm/text/src/lexing.h"
#include "dlm/text/src/number_slots.h"
#include "dlm/text/src/output.h"
#include "dlm/text/src/rewrites.h"
#include "dlm/text/src/segments.h"
#include "dlm/text/src/word_mapper.h"

namespace s2t::dlm::text {

const char* toString(StandardizeStatus status) {
  switch (status) {
    case StandardizeStatus::kOk:
      return "ok";
    case StandardizeStatus::kEmpty:
      return "empty";
    case StandardizeStatus::kNotAMotion:
      return "not a motion";
    case StandardizeStatus::kUnplacedGoal:
      return "unplaced goal";
  }
  return "unknown";
}

struct Standardizer::Impl {
  StandardizerOptions options;
  detail::WordMapper mapper;

  explicit Impl(StandardizerOptions o) : options(std::move(o)), mapper(options) {}

  // Filler and idioms are cleaned up both before mapping (so that "could you" is not mapped
  // word by word) and after it (a mapped or corrected word can complete one).
  StandardizedCommand run(std::string_view text) const {
    StandardizedCommand out;
    detail::Words words = detail::lexWords(text, options, out);
    words = mapper.mapWords(detail::cleanUp(words), out);
    words = detail::extractNumbers(detail::collapseRepeats(detail::cleanUp(words)), out.slots);
    detail::finish(detail::toSegments(words, out.slots), options, out);
    return out;
  }
};

Standardizer::Standardizer(StandardizerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Standardizer::~Standardizer() = default;
Standardizer::Standardizer(Standardizer&&) noexcept = default;
Standardizer& Standardizer::operator=(Standardizer&&) noexcept = default;

StandardizedCommand Standardizer::standardize(std::string_view text) const {
  return impl_->run(text);
}

bool Standardizer::isKnown(const std::string& word) const {
  return impl_->mapper.vocabulary().isKnown(word);
}

bool Standardizer::isMotionWord(const std::string& word) {
  return detail::isMotionWord(word);
}

const std::vector<std::string>& Standardizer::builtinVocabulary() {
  return detail::builtinVocabulary();
}

const StandardizerOptions& Standardizer::options() const {
  return impl_->options;
}

}  // namespace s2t::dlm::text
