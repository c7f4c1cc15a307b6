#include "dlm/training/evaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/random.h"
#include "dlm/synthetic/demonstrator.h"
#include "dlm/synthetic/driver.h"
#include "dlm/training/motion_measures.h"

namespace s2t::dlm::training {

namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(q * v.size())))];
}

/// Counts commands into named bins, keeping the bins' order (given, or first seen).
class BinTable {
 public:
  explicit BinTable(const std::vector<std::string>& bins = {}) {
    for (const auto& b : bins) row(b);
  }
  void add(const std::string& bin, bool refused, bool success, bool pose_success) {
    BinResult& r = row(bin);
    ++r.commands;
    r.refused += refused;
    r.successes += success;
    r.pose_successes += pose_success;
  }
  /// The same, for a command scored against a demonstration as well (cm, deg).
  void add(const std::string& bin, bool refused, bool success, bool pose_success, double rmse_cm, double maoe_deg) {
    add(bin, refused, success, pose_success);
    Sums& s = sums_[index(bin)];
    s.rmse += rmse_cm, s.maoe += maoe_deg, ++s.scored;
  }
  std::vector<BinResult> finish() {
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      BinResult& r = rows_[i];
      if (r.commands == 0) continue;
      r.success_rate = double(r.successes) / r.commands;
      r.pose_success_rate = double(r.pose_successes) / r.commands;
      if (sums_[i].scored) r.rmse_cm = sums_[i].rmse / sums_[i].scored, r.maoe_deg = sums_[i].maoe / sums_[i].scored;
    }
    return rows_;
  }

 private:
  struct Sums {
    double rmse = 0, maoe = 0;
    std::size_t scored = 0;
  };
  std::size_t index(const std::string& bin) {
    for (std::size_t i = 0; i < rows_.size(); ++i)
      if (rows_[i].bin == bin) return i;
    rows_.push_back({});
    rows_.back().bin = bin;
    sums_.push_back({});
    return rows_.size() - 1;
  }
  BinResult& row(const std::string& bin) { return rows_[index(bin)]; }
  std::vector<BinResult> rows_;
  std::vector<Sums> sums_;  ///< beside rows_
};

/// The picked indices of a set of `size` entries.
std::vector<std::size_t> picksOf(std::size_t size, const EvaluationOptions& o) {
  std::vector<std::size_t> picks;
  for (std::size_t i = 0; i < size; i += std::max<std::size_t>(o.stride, 1)) {
    if (o.limit && picks.size() >= o.limit) break;
    picks.push_back(i);
  }
  return picks;
}

/// The knobs of a corruption over a whole set: the paper's mixed speaker hears the other
/// commands of the set, all of them, so that a command's corruption does not depend on the
/// slice (limit, stride) evaluated. The other kinds keep the defaults they always had.
synthetic::CorruptionOptions corruptionOptionsFor(const EvaluationOptions& o, std::vector<std::string> texts) {
  synthetic::CorruptionOptions c;
  if (o.corruption == synthetic::CorruptionKind::kPaperMixedSpeaker) c.other_commands = std::move(texts);
  return c;
}

}  // namespace

const std::vector<std::string>& magnitudeBins() {
  static const std::vector<std::string> bins = {"0-2", "2-4", "4-6", "6-9", "9-12", "turn/stop"};
  return bins;
}

std::string magnitudeBin(const synthetic::Directive& directive) {
  double largest = 0;
  bool translates = false;
  for (const synthetic::Step& step : directive.steps) {
    if (!synthetic::isTranslation(step.action)) continue;
    translates = true;
    largest = std::max(largest, step.distance);
  }
  if (!translates) return "turn/stop";
  if (largest <= 2) return "0-2";
  if (largest <= 4) return "2-4";
  if (largest <= 6) return "4-6";
  if (largest <= 9) return "6-9";
  return "9-12";
}

const std::vector<std::string>& stepsBins() {
  static const std::vector<std::string> bins = {"1", "2", "3+"};
  return bins;
}

std::string stepsBin(const synthetic::Directive& directive) {
  const std::size_t n = directive.steps.size();
  return n <= 1 ? "1" : n == 2 ? "2" : "3+";
}

geometry::Path2 holdToHorizon(const geometry::Path2& trajectory, std::size_t horizon) {
  geometry::Path2 out(trajectory.begin(), trajectory.begin() + std::min(trajectory.size(), horizon));
  const geometry::Pose2 last = out.empty() ? geometry::Pose2{} : out.back();
  out.resize(horizon, last);
  return out;
}

namespace {

/// What one command's answer is: the consensus (or a refusal) and its wall time.
struct Answer {
  model::MotionSamples samples;
  double ms = 0;
};

/// The share of arcing paths among those with a style, or -1 when none has one.
double arcShare(const std::vector<geometry::Path2>& paths) {
  int arcing = 0, styled = 0;
  for (const geometry::Path2& p : paths) {
    const DrivingStyle s = drivingStyle(p);
    styled += s != DrivingStyle::kUndefined;
    arcing += s == DrivingStyle::kArcing;
  }
  return styled ? double(arcing) / styled : -1.0;
}

/// Sums of the motion measures over a set.
class MotionTally {
 public:
  /// Measures one answered command into `c` and the sums.
  void add(const synthetic::Dataset& test, const synthetic::Trajectory& truth, const model::MotionSamples& m,
           std::uint64_t seed, CommandResult& c) {
    const std::vector<geometry::Path2> demos =
        heldOutDemonstrations(truth.directive, test.horizon, test.time_step, seed);
    double nearest = 1e300;
    for (const geometry::Path2& d : demos) nearest = std::min(nearest, shapeDistance(m.consensus, d));
    c.shape_cm = 100.0 * nearest;
    shape_sum_ += c.shape_cm;
    ++out_.commands;
    if (!styleDirective(truth.directive)) return;
    const double model_share = arcShare(m.samples), demo_share = arcShare(demos);
    if (demo_share < 0) return;
    // A sample with no style (it never turned, or never left) counts as neither: its share is
    // of the styled ones, and a command none of whose samples has a style counts as one style.
    const double share = model_share < 0 ? 0.0 : model_share;
    c.arc_share = share, c.demo_arc_share = demo_share;
    ++out_.style_commands;
    arc_sum_ += share, demo_sum_ += demo_share, gap_sum_ += std::abs(share - demo_share);
    both_ += share > 0 && share < 1;
  }
  MotionMeasures finish() const {
    MotionMeasures r = out_;
    if (r.commands) r.shape_cm = shape_sum_ / r.commands;
    if (r.style_commands) {
      r.arc_share = arc_sum_ / r.style_commands, r.demo_arc_share = demo_sum_ / r.style_commands;
      r.style_gap = gap_sum_ / r.style_commands, r.both_styles = double(both_) / r.style_commands;
    }
    return r;
  }

 private:
  MotionMeasures out_;
  double shape_sum_ = 0, arc_sum_ = 0, demo_sum_ = 0, gap_sum_ = 0;
  std::size_t both_ = 0;
};

/// The metrics over the picked utterances, whatever produced the answers.
EvaluationResult score(const synthetic::Dataset& test, const EvaluationOptions& o,
                       const std::function<Answer(std::size_t utterance, const std::string& text)>& answer,
                       const std::function<void(double)>& progress) {
  const std::vector<std::size_t> picks = picksOf(test.utterances.size(), o);
  std::vector<std::string> texts;
  if (o.corruption == synthetic::CorruptionKind::kPaperMixedSpeaker)
    for (const synthetic::Utterance& u : test.utterances) texts.push_back(u.text);
  const synthetic::CorruptionOptions corruption = corruptionOptionsFor(o, std::move(texts));
  BinTable by_magnitude(magnitudeBins()), by_steps(stepsBins());
  MotionTally motion;
  EvaluationResult r;
  std::vector<double> times, finals;
  double rmse_sum = 0, maoe_sum = 0;
  std::size_t successes = 0, pose_successes = 0;
  for (std::size_t n = 0; n < picks.size(); ++n) {
    const synthetic::Utterance& u = test.utterances[picks[n]];
    const synthetic::Trajectory& truth = test.trajectories[u.trajectory];
    const std::string text = o.corruption ? corrupt(u.text, *o.corruption, o.seed + picks[n], corruption).text : u.text;
    const Answer a = answer(picks[n], text);
    const model::MotionSamples& m = a.samples;
    times.push_back(a.ms);
    if (!m.ok()) ++r.refused;

    const geometry::Path2 ours = holdToHorizon(m.consensus, truth.poses.size());
    // A sequence sampled part by part may be longer than the horizon: its end is the consensus's.
    const geometry::Pose2 reached = m.consensus.empty() ? geometry::Pose2{} : m.consensus.back();
    const geometry::Pose2 goal = finalPose(truth.directive);
    const double final_error = geometry::distance(reached, goal);
    finals.push_back(final_error);
    const bool success = final_error <= o.success_radius;
    successes += success;
    const double heading_error = std::abs(geometry::wrapAngle(reached.theta - goal.theta));
    const bool pose_success = success && heading_error <= o.heading_tolerance;
    pose_successes += pose_success;
    double se = 0, ae = 0;
    for (std::size_t i = 0; i < ours.size(); ++i) {
      se += std::pow(geometry::distance(ours[i], truth.poses[i]), 2);
      ae += std::abs(geometry::wrapAngle(ours[i].theta - truth.poses[i].theta));
    }
    const double rmse = std::sqrt(se / ours.size()), maoe = ae / ours.size();  // m, rad
    const double rmse_cm = 100.0 * rmse, maoe_deg = maoe * 180.0 / M_PI;
    by_magnitude.add(magnitudeBin(truth.directive), !m.ok(), success, pose_success, rmse_cm, maoe_deg);
    by_steps.add(stepsBin(truth.directive), !m.ok(), success, pose_success, rmse_cm, maoe_deg);
    rmse_sum += rmse;
    maoe_sum += maoe;
    r.per_command.push_back({picks[n], text, m.standardized, goal, reached, final_error, success, heading_error,
                             pose_success, rmse_cm, maoe_deg});
    if (o.motion_measures && m.ok() && !m.consensus.empty())
      motion.add(test, truth, m, o.seed + picks[n], r.per_command.back());
    if (progress) progress(double(n + 1) / picks.size());
  }
  r.commands = picks.size();
  r.motion = motion.finish();
  r.by_magnitude = by_magnitude.finish();
  r.by_steps = by_steps.finish();
  if (r.commands == 0) return r;
  r.success_rate = double(successes) / r.commands;
  r.pose_success_rate = double(pose_successes) / r.commands;
  r.rmse_cm = 100.0 * rmse_sum / r.commands;
  r.maoe_deg = maoe_sum / r.commands * 180.0 / M_PI;
  r.median_final_error_cm = 100.0 * percentile(finals, 0.5);
  r.median_inference_ms = percentile(times, 0.5);
  r.p95_inference_ms = percentile(times, 0.95);
  return r;
}

}  // namespace

EvaluationResult evaluate(const model::DirectiveModel& model, const synthetic::Dataset& test,
                          const EvaluationOptions& o, const std::function<void(double)>& progress) {
  return score(
      test, o,
      [&](std::size_t utterance, const std::string& text) {
        model::SampleOptions sampling = o.sampling;
        sampling.seed = o.seed + utterance;
        const auto start = std::chrono::steady_clock::now();
        Answer a{model.sample(text, sampling)};
        a.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        return a;
      },
      progress);
}

EvaluationResult evaluateSampler(const Sampler& sampler, const synthetic::Dataset& test, const EvaluationOptions& o,
                                 const std::function<void(double)>& progress) {
  return score(
      test, o,
      [&](std::size_t utterance, const std::string& text) {
        model::SampleOptions sampling = o.sampling;
        sampling.seed = o.seed + utterance;
        const auto start = std::chrono::steady_clock::now();
        Answer a{sampler(text, sampling)};
        a.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        return a;
      },
      progress);
}

CommandSetResult evaluateCommandSet(const model::DirectiveModel& model, const CommandSet& set,
                                    const EvaluationOptions& o, const std::function<void(double)>& progress) {
  const std::vector<std::size_t> picks = picksOf(set.cases.size(), o);
  std::vector<std::string> texts;
  if (o.corruption == synthetic::CorruptionKind::kPaperMixedSpeaker)
    for (const CommandCase& c : set.cases) texts.push_back(c.command);
  const synthetic::CorruptionOptions corruption = corruptionOptionsFor(o, std::move(texts));
  std::vector<int> parts;
  for (const std::size_t i : picks) parts.push_back(set.cases[i].parts);
  std::sort(parts.begin(), parts.end());
  parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
  std::vector<std::string> parts_bins;
  for (const int p : parts) parts_bins.push_back(std::to_string(p));
  BinTable by_kind, by_parts(parts_bins);

  CommandSetResult r;
  std::vector<double> times, finals;
  std::size_t successes = 0, pose_successes = 0;
  for (std::size_t n = 0; n < picks.size(); ++n) {
    const CommandCase& c = set.cases[picks[n]];
    const std::string text =
        o.corruption ? corrupt(c.command, *o.corruption, o.seed + picks[n], corruption).text : c.command;
    model::SampleOptions sampling = o.sampling;
    sampling.seed = o.seed + picks[n];
    const auto start = std::chrono::steady_clock::now();
    const model::MotionSamples m = model.sample(text, sampling);
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());

    CommandSetEntry e;
    e.row = picks[n];
    e.line = c.line;
    e.text = text;
    e.standardized = m.standardized;
    e.kind = c.kind;
    e.parts = c.parts;
    e.refused = !m.ok() || m.consensus.empty();
    e.expected = c.expected;
    e.reached = e.refused ? geometry::Pose2{} : m.consensus.back();
    e.final_error = geometry::distance(e.reached, e.expected);
    e.success = e.final_error <= o.success_radius;
    e.final_heading_error = std::abs(geometry::wrapAngle(e.reached.theta - e.expected.theta));
    e.pose_success = e.success && e.final_heading_error <= o.heading_tolerance;
    r.refused += e.refused;
    successes += e.success;
    pose_successes += e.pose_success;
    finals.push_back(e.final_error);
    by_kind.add(e.kind, e.refused, e.success, e.pose_success);
    by_parts.add(std::to_string(e.parts), e.refused, e.success, e.pose_success);
    r.per_command.push_back(std::move(e));
    if (progress) progress(double(n + 1) / picks.size());
  }
  r.commands = picks.size();
  r.by_kind = by_kind.finish();
  r.by_parts = by_parts.finish();
  if (r.commands == 0) return r;
  r.success_rate = double(successes) / r.commands;
  r.pose_success_rate = double(pose_successes) / r.commands;
  r.median_final_error_cm = 100.0 * percentile(finals, 0.5);
  r.median_inference_ms = percentile(times, 0.5);
  r.p95_inference_ms = percentile(times, 0.95);
  return r;
}

EvaluationResult evaluateDriverFloor(const synthetic::Dataset& test, const EvaluationOptions& o, int demos_per_driver,
                                     const std::function<void(double)>& progress) {
  if (demos_per_driver < 1) throw std::invalid_argument("evaluateDriverFloor: demos_per_driver must be >= 1");
  const std::vector<synthetic::DriverStyle> drivers = synthetic::trainingDrivers();
  synthetic::DemoConfig demo;
  demo.horizon = test.horizon;
  demo.time_step = test.time_step;
  return score(
      test, o,
      [&](std::size_t utterance, const std::string&) {
        const synthetic::Directive& directive = test.trajectories[test.utterances[utterance].trajectory].directive;
        std::vector<geometry::Path2> demos;
        core::SplitMix64 seeds(o.seed + utterance);
        for (const synthetic::DriverStyle& driver : drivers)
          for (int k = 0; k < demos_per_driver; ++k)
            demos.push_back(
                demonstrate(directive, driver, seeds.next(), synthetic::demoConfigFor(directive, demo)).poses);
        Answer a;
        a.samples.status = model::MotionSamples::Status::kOk;
        a.samples.standardized = describe(directive);
        a.samples.consensus = model::consensusOf(demos);
        return a;
      },
      progress);
}

}  // namespace s2t::dlm::training
