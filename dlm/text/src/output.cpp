#include "dlm/text/src/output.h"

#include <algorithm>
#include <string>

#include "dlm/text/src/lexicon.h"
#include "dlm/text/src/number_slots.h"
#include "dlm/text/src/unplaced_goals.h"

namespace s2t::dlm::text::detail {
namespace {

void addWarnings(const StandardizerOptions& options, StandardizedCommand& out) {
  auto note = [&out](const std::string& s) { out.message += (out.message.empty() ? "" : "; ") + s; };
  if (out.truncated) {
    note("input truncated to " + std::to_string(options.max_chars) + " characters / " +
         std::to_string(options.max_words) + " words");
  }
  if (out.invalid_utf8) note("invalid UTF-8 bytes dropped");
  if (out.non_ascii) note("non-ASCII characters mapped or dropped");
  if (!out.unknown_words.empty() && !options.keep_unknown_words) {
    std::string list;
    for (std::size_t i = 0; i < out.unknown_words.size() && i < 5; ++i) {
      list += (i == 0 ? "" : ", ") + out.unknown_words[i];
    }
    if (out.unknown_words.size() > 5) list += ", ...";
    note("unknown words dropped: " + list);
  }
}

}  // namespace

void finish(const std::vector<Words>& segments, const StandardizerOptions& options, StandardizedCommand& out) {
  std::size_t slot = 0;
  bool motion = false;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    for (const auto& w : segments[s]) {
      if (w == Standardizer::kNumberToken) {
        if (out.slots[slot].kind != QuantityKind::kCount) motion = true;
        out.slots[slot++].segment = s;
      } else if (isMotionWord(w) || isUnitWord(w)) {
        motion = true;  // "a couple of m" is a distance: the model gives it a direction
      }
    }
    out.segments.push_back(join(segments[s]));
    out.text += (out.text.empty() ? "" : " then ") + out.segments.back();
  }
  if (out.segments.empty()) {
    out.status = StandardizeStatus::kEmpty;
    out.message =
        out.unknown_words.empty() ? "empty command: no words, or only filler" : "no known word in the command";
    if (!out.unknown_words.empty()) out.status = StandardizeStatus::kNotAMotion;
  } else {
    out.status = motion ? StandardizeStatus::kOk : StandardizeStatus::kNotAMotion;
    if (!motion) out.message = "not a motion: no motion word or distance/angle in the command";
  }
  if (out.status == StandardizeStatus::kOk && std::any_of(segments.begin(), segments.end(), namesAnUnplacedGoal)) {
    out.status = StandardizeStatus::kUnplacedGoal;
    out.message =
        "where is that? The command names where to go but not how far or which way (say, for example, "
        "\"the door is 3 m ahead of you\" or \"I'm 2 m to your left\")";
  }
  addWarnings(options, out);
}

}  // namespace s2t::dlm::text::detail
