// The composer (dlm/synthetic/src/composer.h), through speak() with compositional = 1: it
// never says a held-out or blind word, the standardizer reads what it says (one segment per
// step, every distance exact in metres), and it covers the forms it was built for.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "core/random.h"
#include "dlm/synthetic/directive.h"
#include "dlm/synthetic/leader.h"
#include "dlm/text/standardizer.h"
#include "geometry/pose.h"

using namespace s2t::dlm::synthetic;
namespace text = s2t::dlm::text;

namespace {
using s2t::geometry::kPi;

std::vector<std::string> tokens(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : s) {
    const char c = char(std::tolower(static_cast<unsigned char>(ch)));
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '\'')
      cur += c;
    else if (!cur.empty())
      out.push_back(cur), cur.clear();
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::vector<LeaderStyle> composingLeaders() {
  auto leaders = trainingLeaders();
  for (auto& l : leaders) l.compositional = 1.0;
  return leaders;
}

// Every Action and Magnitude, distances 0.1 to 12 m (short ones common), turns up to 180 deg.
Step randomStep(s2t::core::SplitMix64& r, const LeaderStyle& st) {
  const double u = r.uniform();
  const double d = std::min(12.0, chooseDistance(0.1 + 11.9 * u * u, st, r.next()));
  const Action axes[] = {Action::Forward, Action::Backward, Action::Left, Action::Right};
  const Magnitude vague[] = {Magnitude::Unstated, Magnitude::Small, Magnitude::Couple, Magnitude::Few};
  const double sign = r.chance(0.5) ? 1.0 : -1.0;
  switch (r.below(12)) {
    case 0:
    case 1:
    case 2: {
      const Action a = axes[r.below(4)];
      return a == Action::Forward    ? Step::forward(d)
             : a == Action::Backward ? Step::backward(d)
             : a == Action::Left     ? Step::left(d)
                                     : Step::right(d);
    }
    case 3:
      return Step::vague(axes[r.below(4)], vague[r.below(4)]);
    case 4:
      if (r.chance(0.3)) return Step::diagonal(d, sign * double(2 + r.below(15)) * kPi / 36);  // 10-80 deg, said
      return Step::diagonal(d, sign * (r.chance(0.5) ? kPi / 4 : 3 * kPi / 4));
    case 5:
    case 6:
      return Step::turn(sign * chooseAngle(r.uniform(0.17, kPi), st, r.next()));
    case 7:
      return Step::turn(sign, r.chance(0.5) ? Magnitude::Unstated : Magnitude::Slight);
    case 8:
      return r.chance(0.5) ? Step::turnAround() : Step::stop();
    case 9:
    case 10:
      return Step::goal(d, std::vector<double>{0, kPi / 4, -kPi / 4, kPi / 2, -kPi / 2, kPi}[r.below(6)]);
    default:
      return Step::undirected(d);
  }
}

Directive randomDirective(s2t::core::SplitMix64& r, const LeaderStyle& st) {
  std::vector<Step> steps;
  const std::size_t n = 1 + r.below(3);
  for (std::size_t i = 0; i < n; ++i) steps.push_back(randomStep(r, st));
  return Directive(steps);
}

// The distances (m) a step says as numbers: a small move to the side is said as half a metre.
std::vector<double> saidDistances(const Step& s) {
  if (!isTranslation(s.action)) return {};
  if (s.magnitude == Magnitude::Stated) return {s.distance};
  if (s.magnitude == Magnitude::Small && (s.action == Action::Left || s.action == Action::Right)) return {0.5};
  return {};
}

// A diagonal at a bearing other than 45 deg that the standardizer says as the turn to face the
// goal and the drive there (dlm/text/src/direction_phrases.h: from 6 m, or past the widest
// trained bearing of 80 deg): two segments, the distance in the second.
bool saidAsTurnAndDrive(const Step& s) {
  const double bearing = std::abs(s.angle);
  if (s.action != Action::Diagonal || s.magnitude != Magnitude::Stated || bearing > M_PI / 2 + 1e-9) return false;
  if (std::abs(bearing - M_PI / 4) < 1e-6) return false;
  return s.distance >= 6.0 || bearing > 80.0 * M_PI / 180.0 + 1e-9;
}

// The distances each segment of the reading should carry, segment by segment.
std::vector<std::vector<double>> saidDistancesBySegment(const Directive& d) {
  std::vector<std::vector<double>> out;
  for (const Step& s : d.steps) {
    if (saidAsTurnAndDrive(s)) out.push_back({});
    out.push_back(saidDistances(s));
  }
  return out;
}

struct Sample {
  Directive directive;
  std::string said;
};

std::vector<Sample> composed(int n, std::uint64_t seed) {
  const auto leaders = composingLeaders();
  s2t::core::SplitMix64 r(seed);
  std::vector<Sample> out;
  for (int i = 0; i < n; ++i) {
    const LeaderStyle& st = leaders[std::size_t(i) % leaders.size()];
    Directive d = randomDirective(r, st);
    out.push_back({d, speak(d, st, r.next())});
  }
  return out;
}
}  // namespace

TEST(Composer, NeverSaysAHeldOutOrBlindWord) {
  std::set<std::string> banned(heldOutWords().begin(), heldOutWords().end());
  banned.insert(blindWords().begin(), blindWords().end());
  for (const auto& s : composed(20000, 11))
    for (const auto& w : tokens(s.said)) ASSERT_FALSE(banned.count(w)) << "said '" << w << "': " << s.said;
}

TEST(Composer, TheStandardizerReadsWhatItSays) {
  const text::Standardizer standardizer;
  const auto samples = composed(2000, 5);
  int ok = 0, segments = 0, distances = 0, shown = 0;
  for (const auto& s : samples) {
    const auto out = standardizer.standardize(s.said);
    const bool is_ok = out.ok();
    const auto wanted = saidDistancesBySegment(s.directive);
    const bool seg = out.segments.size() == wanted.size();
    bool dist = seg;
    if (seg) {
      std::vector<std::vector<double>> got(wanted.size());
      for (const auto& slot : out.slots)
        if (slot.kind == text::QuantityKind::kDistance && slot.segment < got.size())
          got[slot.segment].push_back(slot.value);
      for (std::size_t i = 0; i < got.size() && dist; ++i) {
        const auto& want = wanted[i];
        dist = got[i].size() == want.size();
        for (std::size_t k = 0; dist && k < want.size(); ++k) dist = std::abs(got[i][k] - want[k]) < 1e-6;
      }
    }
    ok += is_ok, segments += seg, distances += dist;
    if ((!is_ok || !seg || !dist) && shown++ < 25)
      std::printf("unread: [%s] %s -> %zu segment(s): %s\n", describe(s.directive).c_str(), s.said.c_str(),
                  out.segments.size(), out.text.c_str());
  }
  const double n = double(samples.size());
  std::printf("standardizer on %zu composed utterances: ok %.2f%%, segments %.2f%%, distances %.2f%%\n", samples.size(),
              100 * ok / n, 100 * segments / n, 100 * distances / n);
  EXPECT_GE(ok / n, 0.98);
  EXPECT_GE(segments / n, 0.98);
  EXPECT_GE(distances / n, 0.98);
}

TEST(Composer, CoversTheFormsItWasBuiltFor) {
  std::string all;
  int three = 0;
  for (const auto& s : composed(6000, 3)) {
    std::string t = s.said;
    for (char& c : t) c = char(std::tolower(static_cast<unsigned char>(c)));
    all += " " + t + " ";
    three += s.directive.steps.size() == 3;
  }
  EXPECT_GT(three, 1000);
  for (const char* w : {" to the left",
                        " towards your ",
                        " on your left",
                        " in front",
                        " straight ahead",
                        " backwards",
                        "i'm ",
                        "my friend is",
                        "come to me",
                        " the charger is",
                        "there's a ",
                        " ahead of you",
                        " behind you",
                        " please",
                        "could you ",
                        "would you mind ",
                        " thanks",
                        " um ",
                        " uh ",
                        " go go ",
                        " m ",
                        " meters",
                        " metres",
                        " cm",
                        " centimeters",
                        " feet",
                        " foot ",
                        " ft",
                        " inches",
                        " yards",
                        " degrees",
                        " deg",
                        " and then ",
                        " then ",
                        " after that",
                        ", then ",
                        "first ",
                        " and finally ",
                        " followed by ",
                        " a couple of ",
                        " a few ",
                        " a little",
                        " half a meter",
                        " a meter",
                        " two and a half ",
                        " point ",
                        " clockwise",
                        "u-turn",
                        "forward-",
                        " degrees to the ",
                        " ahead and to the ",
                        " ahead of you and to your ",
                        "come here",
                        "go to it",
                        "go there"})
    EXPECT_NE(all.find(w), std::string::npos) << "never said: '" << w << "'";
}

TEST(Composer, SameSeedSameWordsAndEveryLengthIsSpoken) {
  const auto leaders = composingLeaders();
  const Directive three({Step::forward(2), Step::turn(kPi / 2, Magnitude::Unstated), Step::goal(3, kPi)});
  for (const auto& st : leaders) {
    EXPECT_EQ(speak(three, st, 9), speak(three, st, 9));
    std::set<std::string> own;
    for (int s = 0; s < 30; ++s) own.insert(speak(three, st, std::uint64_t(s)));
    EXPECT_GE(own.size(), 25u) << st.name;
  }
  EXPECT_FALSE(speak(Directive(Step::forward(0.1)), leaders[0], 1).empty());
  EXPECT_FALSE(speak(Directive(Step::left(12)), leaders[0], 1).empty());
  EXPECT_FALSE(speak(Directive(Step::turn(-kPi)), leaders[0], 1).empty());
}
