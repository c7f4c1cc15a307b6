#include "speech/audio.h"

#include <speex/speex_resampler.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>

namespace s2t::speech {
namespace {

constexpr std::uint16_t kFormatPcm = 1, kFormatFloat = 3, kFormatExtensible = 0xFFFE;
constexpr int kResamplerQuality = 8;  // speexdsp's scale 0..10; 8 is transparent for speech

std::uint32_t le32(const std::string& b, std::size_t at) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(b[at])) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 1])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 2])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 3])) << 24;
}

std::uint16_t le16(const std::string& b, std::size_t at) {
  return static_cast<std::uint16_t>(static_cast<unsigned char>(b[at]) | static_cast<unsigned char>(b[at + 1]) << 8);
}

struct Format {
  std::uint16_t tag = 0;
  int channels = 0;
  int rate = 0;
  int bits = 0;
};

Format readFormat(const std::string& b, std::size_t at, std::uint32_t size, const std::string& source) {
  if (size < 16) throw AudioError(source, "the fmt chunk is " + std::to_string(size) + " bytes, fewer than 16");
  Format f;
  f.tag = le16(b, at);
  f.channels = le16(b, at + 2);
  f.rate = static_cast<int>(le32(b, at + 4));
  f.bits = le16(b, at + 14);
  if (f.tag == kFormatExtensible && size >= 26) f.tag = le16(b, at + 24);  // the sub-format GUID's first two bytes
  if (f.tag != kFormatPcm && f.tag != kFormatFloat)
    throw AudioError(source, "format tag " + std::to_string(f.tag) +
                                 " is compressed audio; give PCM or float samples (sox FILE -b 16 out.wav converts)");
  if (f.channels < 1 || f.channels > 32) throw AudioError(source, std::to_string(f.channels) + " channels");
  if (f.rate < 4000 || f.rate > 192000)
    throw AudioError(source, "sample rate " + std::to_string(f.rate) + " Hz is outside 4 kHz .. 192 kHz");
  const bool ok_bits = f.tag == kFormatPcm ? (f.bits == 8 || f.bits == 16 || f.bits == 24 || f.bits == 32)
                                           : (f.bits == 32 || f.bits == 64);
  if (!ok_bits) throw AudioError(source, std::to_string(f.bits) + "-bit samples are not read");
  return f;
}

float sampleAt(const std::string& b, std::size_t at, const Format& f) {
  if (f.tag == kFormatFloat) {
    if (f.bits == 32) {
      float v;
      const std::uint32_t u = le32(b, at);
      std::memcpy(&v, &u, 4);
      return std::isfinite(v) ? std::clamp(v, -1.0f, 1.0f) : 0.0f;
    }
    std::uint64_t u = static_cast<std::uint64_t>(le32(b, at)) | static_cast<std::uint64_t>(le32(b, at + 4)) << 32;
    double v;
    std::memcpy(&v, &u, 8);
    return std::isfinite(v) ? static_cast<float>(std::clamp(v, -1.0, 1.0)) : 0.0f;
  }
  switch (f.bits) {
    case 8:
      return (static_cast<unsigned char>(b[at]) - 128) / 128.0f;
    case 16:
      return static_cast<std::int16_t>(le16(b, at)) / 32768.0f;
    case 24: {
      const std::uint32_t u = static_cast<std::uint32_t>(static_cast<unsigned char>(b[at])) |
                              static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 1])) << 8 |
                              static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 2])) << 16;
      return static_cast<std::int32_t>(u << 8) / 2147483648.0f;
    }
    default:
      return static_cast<std::int32_t>(le32(b, at)) / 2147483648.0f;
  }
}

std::int16_t toInt16(float v) {
  return static_cast<std::int16_t>(std::lround(std::clamp(v, -1.0f, 1.0f) * 32767.0f));
}

}  // namespace

Audio toFrontEndAudio(const std::vector<float>& samples, int channels, int rate) {
  const std::size_t frames = samples.size() / static_cast<std::size_t>(channels);
  std::vector<float> mono(frames);
  for (std::size_t i = 0; i < frames; ++i) {
    float sum = 0.0f;
    for (int c = 0; c < channels; ++c) sum += samples[i * channels + c];
    mono[i] = sum / channels;
  }
  if (rate != kSampleRate && !mono.empty()) {
    int err = 0;
    std::unique_ptr<SpeexResamplerState, void (*)(SpeexResamplerState*)> st(
        speex_resampler_init(1, rate, kSampleRate, kResamplerQuality, &err), speex_resampler_destroy);
    if (!st || err != RESAMPLER_ERR_SUCCESS) throw AudioError("<resampler>", speex_resampler_strerror(err));
    speex_resampler_skip_zeros(st.get());
    std::vector<float> out(static_cast<std::size_t>(std::ceil(frames * double(kSampleRate) / rate)) + 64);
    spx_uint32_t in_len = static_cast<spx_uint32_t>(mono.size()), out_len = static_cast<spx_uint32_t>(out.size());
    speex_resampler_process_float(st.get(), 0, mono.data(), &in_len, out.data(), &out_len);
    // Flush the filter's delay with zeros so the last samples come out too.
    const int latency = speex_resampler_get_input_latency(st.get());
    std::vector<float> zeros(static_cast<std::size_t>(latency), 0.0f);
    spx_uint32_t z_len = static_cast<spx_uint32_t>(zeros.size());
    spx_uint32_t tail_len = static_cast<spx_uint32_t>(out.size()) - out_len;
    speex_resampler_process_float(st.get(), 0, zeros.data(), &z_len, out.data() + out_len, &tail_len);
    out.resize(std::min<std::size_t>(out_len + tail_len,
                                     static_cast<std::size_t>(std::llround(frames * double(kSampleRate) / rate))));
    mono.swap(out);
  }
  Audio a;
  a.samples.reserve(mono.size());
  for (float v : mono) a.samples.push_back(toInt16(v));
  return a;
}

Audio parseWav(const std::string& b, const std::string& source) {
  if (b.size() < 12) throw AudioError(source, "too short for a WAV header (" + std::to_string(b.size()) + " bytes)");
  if (b.compare(0, 4, "RIFF") != 0 || b.compare(8, 4, "WAVE") != 0)
    throw AudioError(source, "not a WAV file (no RIFF/WAVE header)");
  Format fmt;
  bool have_fmt = false;
  std::size_t at = 12;
  while (at + 8 <= b.size()) {
    const std::string id = b.substr(at, 4);
    const std::uint32_t size = le32(b, at + 4);
    const std::size_t body = at + 8;
    if (id == "fmt ") {
      if (body + size > b.size()) throw AudioError(source, "truncated in the fmt chunk");
      fmt = readFormat(b, body, size, source);
      have_fmt = true;
    } else if (id == "data") {
      if (!have_fmt) throw AudioError(source, "the data chunk comes before the fmt chunk");
      const std::size_t frame_bytes = static_cast<std::size_t>(fmt.bits / 8) * fmt.channels;
      // A streaming writer leaves size 0 or 0xFFFFFFFF: then the data runs to the end.
      const bool open_ended = size == 0 || size == 0xFFFFFFFFu;
      if (!open_ended && body + size > b.size())
        throw AudioError(source, "truncated: the data chunk says " + std::to_string(size) + " bytes, the file has " +
                                     std::to_string(b.size() - body));
      const std::size_t bytes = open_ended ? b.size() - body : size;
      const std::size_t frames = bytes / frame_bytes;
      std::vector<float> samples(frames * fmt.channels);
      for (std::size_t i = 0; i < samples.size(); ++i) samples[i] = sampleAt(b, body + i * (fmt.bits / 8), fmt);
      return toFrontEndAudio(samples, fmt.channels, fmt.rate);
    }
    at = body + size + (size & 1u);  // chunks are padded to even sizes
  }
  throw AudioError(source, have_fmt ? "no data chunk" : "no fmt chunk");
}

Audio readWav(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw AudioError(path, "cannot open the file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parseWav(bytes, path);
}

Audio parseRawPcm(const std::string& bytes) {
  Audio a;
  a.samples.resize(bytes.size() / 2);
  for (std::size_t i = 0; i < a.samples.size(); ++i) a.samples[i] = static_cast<std::int16_t>(le16(bytes, 2 * i));
  return a;
}

void writeWav(const std::string& path, const Audio& audio) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw AudioError(path, "cannot write the file");
  const auto put32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.put(static_cast<char>(v >> (8 * i) & 0xFF));
  };
  const auto put16 = [&](std::uint16_t v) {
    out.put(static_cast<char>(v & 0xFF));
    out.put(static_cast<char>(v >> 8));
  };
  const std::uint32_t data_bytes = static_cast<std::uint32_t>(audio.samples.size() * 2);
  out.write("RIFF", 4);
  put32(36 + data_bytes);
  out.write("WAVEfmt ", 8);
  put32(16);
  put16(kFormatPcm);
  put16(1);
  put32(kSampleRate);
  put32(kSampleRate * 2);
  put16(2);
  put16(16);
  out.write("data", 4);
  put32(data_bytes);
  for (std::int16_t s : audio.samples) put16(static_cast<std::uint16_t>(s));
  if (!out) throw AudioError(path, "write failed");
}

double rmsLevel(const Audio& audio) {
  if (audio.samples.empty()) return 0.0;
  double sum = 0.0;
  for (std::int16_t s : audio.samples) sum += double(s) * s;
  return std::sqrt(sum / audio.samples.size());
}

}  // namespace s2t::speech
