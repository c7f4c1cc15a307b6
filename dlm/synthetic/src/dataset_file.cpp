#include "dlm/synthetic/dataset_file.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "core/hash.h"

namespace s2t::dlm::synthetic {
namespace {

constexpr char kMagic[8] = {'S', '2', 'T', 'D', 'L', 'M', 'D', 'S'};
constexpr const char* kSource = "dlm dataset";  // bytes in memory have no file name

class Writer {
 public:
  std::vector<std::uint8_t> bytes;
  void u8(std::uint32_t v) { bytes.push_back(std::uint8_t(v)); }
  void u16(std::uint32_t v) {
    for (int i = 0; i < 2; ++i) u8((v >> (8 * i)) & 0xFF);
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) u8((v >> (8 * i)) & 0xFF);
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) u8(std::uint32_t((v >> (8 * i)) & 0xFF));
  }
  void f32(double v) {
    const float f = float(v);
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    u32(u);
  }
  void str(const std::string& s) {
    if (s.size() > 0xFFFF) throw std::invalid_argument("dlm dataset: string longer than 65535 bytes");
    u16(std::uint32_t(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
};

class Reader {
 public:
  Reader(const std::vector<std::uint8_t>& b, std::size_t end) : b_(b), end_(end) {}
  /// A little-endian unsigned integer of n <= 8 bytes (a wider read would shift past 64 bits).
  std::uint64_t uint(int n, const char* what) {
    if (n < 0 || n > 8) throw std::logic_error("dlm dataset: an integer of more than 8 bytes");
    need(std::size_t(n), what);
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= std::uint64_t(b_[pos_ + std::size_t(i)]) << (8 * i);
    pos_ += std::size_t(n);
    return v;
  }
  float f32(const char* what) {
    const std::uint32_t u = std::uint32_t(uint(4, what));
    float f;
    std::memcpy(&f, &u, 4);
    return f;
  }
  std::string str(const char* what) {
    const std::size_t n = std::size_t(uint(2, what));
    need(n, what);
    std::string s(b_.begin() + long(pos_), b_.begin() + long(pos_ + n));
    pos_ += n;
    return s;
  }
  void skip(std::size_t n, const char* what) {
    need(n, what);
    pos_ += n;
  }
  std::size_t pos() const { return pos_; }

 private:
  void need(std::size_t n, const char* what) {
    if (pos_ + n > end_)
      throw DatasetError(kSource, "truncated file: needs " + std::to_string(n) + " more bytes for " + what +
                                      " at byte " + std::to_string(pos_) + " of " + std::to_string(end_));
  }
  const std::vector<std::uint8_t>& b_;
  std::size_t end_, pos_ = 0;
};

}  // namespace

std::vector<std::uint8_t> serialize(const Dataset& ds) {
  Writer w;
  w.bytes.insert(w.bytes.end(), std::begin(kMagic), std::end(kMagic));
  w.u32(kDatasetVersion);
  w.u32(std::uint32_t(ds.split));
  w.u64(ds.seed);
  w.u32(std::uint32_t(ds.horizon));
  w.f32(ds.time_step);
  w.u32(std::uint32_t(ds.leaders.size()));
  w.u32(std::uint32_t(ds.drivers.size()));
  w.u32(std::uint32_t(ds.sessions.size()));
  w.u32(std::uint32_t(ds.trajectories.size()));
  w.u32(std::uint32_t(ds.utterances.size()));
  for (const auto& n : ds.leaders) w.str(n);
  for (const auto& n : ds.drivers) w.str(n);
  for (const Session& s : ds.sessions) {
    w.u16(s.leader), w.u16(s.driver);
    w.f32(s.start.x), w.f32(s.start.y), w.f32(s.start.theta);
    w.u32(s.first_trajectory), w.u32(s.trajectories);
  }
  for (const Trajectory& t : ds.trajectories) {
    if (t.poses.size() != std::size_t(ds.horizon))
      throw std::invalid_argument("dlm::synthetic::serialize: trajectory is not H poses");
    w.u32(t.session);
    w.u8(std::uint32_t(t.directive.steps.size()));
    for (const Step& s : t.directive.steps) {
      w.u8(std::uint32_t(s.action)), w.u8(std::uint32_t(s.magnitude)), w.u8(s.direction_stated ? 1 : 0);
      w.f32(s.distance), w.f32(s.angle);
    }
    w.u8(std::uint32_t(t.moving_poses));
    for (const geometry::Pose2& p : t.poses) w.f32(p.x), w.f32(p.y), w.f32(p.theta);
  }
  for (const Utterance& u : ds.utterances) {
    w.u32(u.trajectory);
    w.u8(u.paraphrase ? 1 : 0);
    w.str(u.text);
  }
  w.u64(core::fnv1a(w.bytes.data(), w.bytes.size()));
  return std::move(w.bytes);
}

Dataset deserialize(const std::vector<std::uint8_t>& b) {
  if (b.size() < sizeof kMagic || std::memcmp(b.data(), kMagic, sizeof kMagic) != 0)
    throw DatasetError(kSource, "not a dataset file (wrong magic; expected \"S2TDLMDS\")");
  if (b.size() < sizeof kMagic + 4 + 8) throw DatasetError(kSource, "truncated file: no room for the header");
  Reader head(b, b.size());
  head.uint(8, "magic");
  const auto version = std::uint32_t(head.uint(4, "version"));
  if (version != kDatasetVersion)
    throw DatasetError(kSource, "version " + std::to_string(version) + " is not supported (this reader knows " +
                                    std::to_string(kDatasetVersion) + ")");
  const std::size_t body = b.size() - 8;
  std::uint64_t stored = 0;
  for (int i = 0; i < 8; ++i) stored |= std::uint64_t(b[body + std::size_t(i)]) << (8 * i);
  Reader r(b, body);
  r.skip(sizeof kMagic + 4, "magic and version");
  Dataset ds;
  const auto split = r.uint(4, "split");
  if (split > std::uint64_t(Split::Blind))
    throw DatasetError(kSource, "corrupt file: unknown split " + std::to_string(split));
  ds.split = Split(split);
  ds.seed = r.uint(8, "seed");
  ds.horizon = int(r.uint(4, "horizon"));
  ds.time_step = r.f32("time step");
  const auto nl = r.uint(4, "counts"), nd = r.uint(4, "counts"), ns = r.uint(4, "counts"), nt = r.uint(4, "counts"),
             nu = r.uint(4, "counts");
  // Cheap bound before allocating: each record takes at least a few bytes.
  if (nl + nd + ns + nt + nu > body) throw DatasetError(kSource, "truncated or corrupt file: counts exceed its size");
  if (core::fnv1a(b.data(), body) != stored)
    throw DatasetError(kSource,
                       "corrupt or truncated file: checksum mismatch (" + std::to_string(b.size()) + " bytes)");
  for (std::uint64_t i = 0; i < nl; ++i) ds.leaders.push_back(r.str("leader name"));
  for (std::uint64_t i = 0; i < nd; ++i) ds.drivers.push_back(r.str("driver name"));
  for (std::uint64_t i = 0; i < ns; ++i) {
    Session s;
    s.leader = std::uint16_t(r.uint(2, "session")), s.driver = std::uint16_t(r.uint(2, "session"));
    s.start.x = r.f32("session"), s.start.y = r.f32("session"), s.start.theta = r.f32("session");
    s.first_trajectory = std::uint32_t(r.uint(4, "session")), s.trajectories = std::uint32_t(r.uint(4, "session"));
    ds.sessions.push_back(s);
  }
  for (std::uint64_t i = 0; i < nt; ++i) {
    Trajectory t;
    t.session = std::uint32_t(r.uint(4, "trajectory"));
    const auto steps = r.uint(1, "trajectory");
    for (std::uint64_t k = 0; k < steps; ++k) {
      Step s;
      s.action = Action(r.uint(1, "step")), s.magnitude = Magnitude(r.uint(1, "step"));
      s.direction_stated = r.uint(1, "step") != 0;
      s.distance = r.f32("step"), s.angle = r.f32("step");
      t.directive.steps.push_back(s);
    }
    t.moving_poses = int(r.uint(1, "trajectory"));
    for (int k = 0; k < ds.horizon; ++k) {
      geometry::Pose2 p;
      p.x = r.f32("pose"), p.y = r.f32("pose"), p.theta = r.f32("pose");
      t.poses.push_back(p);
    }
    ds.trajectories.push_back(std::move(t));
  }
  for (std::uint64_t i = 0; i < nu; ++i) {
    Utterance u;
    u.trajectory = std::uint32_t(r.uint(4, "utterance"));
    if (u.trajectory >= nt) throw DatasetError(kSource, "corrupt file: utterance refers to a missing trajectory");
    u.paraphrase = r.uint(1, "utterance") != 0;
    u.text = r.str("utterance text");
    ds.utterances.push_back(std::move(u));
  }
  if (r.pos() != body) throw DatasetError(kSource, "corrupt file: " + std::to_string(body - r.pos()) + " stray bytes");
  return ds;
}

void writeDataset(const Dataset& ds, const std::string& path) {
  const auto bytes = serialize(ds);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw DatasetError(path, "cannot open for writing");
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  if (!out) throw DatasetError(path, "failed writing");
}

Dataset readDataset(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DatasetError(path, "cannot open (missing or unreadable)");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    return deserialize(bytes);
  } catch (const DatasetError& e) {
    throw DatasetError(path, e.problem());
  }
}

}  // namespace s2t::dlm::synthetic
