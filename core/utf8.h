#pragma once
// Text that must be valid UTF-8 (JSON, messages): bytes that are not are
// replaced, one U+FFFD REPLACEMENT CHARACTER per bad byte, so a writer never
// throws on a user's bytes and the reader sees where they were.
// Pure functions; thread-safe.

#include <cstddef>
#include <string>
#include <string_view>

namespace s2t::core {

/// The length (1 to 4 bytes) of the valid UTF-8 sequence starting at `text[i]`,
/// 0 when the byte there starts none; `code` receives its code point when valid.
/// Requires i < text.size().
std::size_t utf8SequenceAt(std::string_view text, std::size_t i, unsigned& code);

/// The number of bytes of `text` that are not part of a valid UTF-8 sequence
/// (overlong forms, surrogates and code points above U+10FFFF are invalid).
std::size_t invalidUtf8Bytes(std::string_view text);

/// `text` with every invalid byte replaced by U+FFFD (valid text is returned as it is).
std::string toValidUtf8(std::string_view text);

}  // namespace s2t::core
