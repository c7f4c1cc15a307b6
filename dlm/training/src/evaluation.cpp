#include "dlm/training/evaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/random.h"
#include "dlm/synthetic/demonstrator.h"
#include "dlm/synthetic/driver.h"

namespace s2t::dlm::training {

namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(q * v.size())))];
}

}  // namespace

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

/// The metrics over the picked utterances, whatever produced the answers.
EvaluationResult score(const synthetic::Dataset& test, const EvaluationOptions& o,
                       const std::function<Answer(std::size_t utterance, const std::string& text)>& answer,
                       const std::function<void(double)>& progress) {
  std::vector<std::size_t> picks;
  for (std::size_t i = 0; i < test.utterances.size(); i += std::max<std::size_t>(o.stride, 1)) {
    if (o.limit && picks.size() >= o.limit) break;
    picks.push_back(i);
  }
  EvaluationResult r;
  std::vector<double> times, finals;
  double rmse_sum = 0, maoe_sum = 0;
  std::size_t successes = 0, pose_successes = 0;
  for (std::size_t n = 0; n < picks.size(); ++n) {
    const synthetic::Utterance& u = test.utterances[picks[n]];
    const synthetic::Trajectory& truth = test.trajectories[u.trajectory];
    const std::string text = o.corruption ? corrupt(u.text, *o.corruption, o.seed + picks[n]).text : u.text;
    const Answer a = answer(picks[n], text);
    const model::MotionSamples& m = a.samples;
    times.push_back(a.ms);
    if (!m.ok()) ++r.refused;

    const geometry::Path2 ours = holdToHorizon(m.consensus, truth.poses.size());
    const geometry::Pose2 goal = finalPose(truth.directive);
    const double final_error = geometry::distance(ours.back(), goal);
    finals.push_back(final_error);
    const bool success = final_error <= o.success_radius;
    successes += success;
    const double heading_error = std::abs(geometry::wrapAngle(ours.back().theta - goal.theta));
    const bool pose_success = success && heading_error <= o.heading_tolerance;
    pose_successes += pose_success;
    double se = 0, ae = 0;
    for (std::size_t i = 0; i < ours.size(); ++i) {
      se += std::pow(geometry::distance(ours[i], truth.poses[i]), 2);
      ae += std::abs(geometry::wrapAngle(ours[i].theta - truth.poses[i].theta));
    }
    const double rmse = std::sqrt(se / ours.size()), maoe = ae / ours.size();  // m, rad
    rmse_sum += rmse;
    maoe_sum += maoe;
    r.per_command.push_back({picks[n], text, m.standardized, goal, ours.back(), final_error, success, heading_error,
                             pose_success, 100.0 * rmse, maoe * 180.0 / M_PI});
    if (progress) progress(double(n + 1) / picks.size());
  }
  r.commands = picks.size();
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
            demos.push_back(demonstrate(directive, driver, seeds.next(), demo).poses);
        Answer a;
        a.samples.status = model::MotionSamples::Status::kOk;
        a.samples.standardized = describe(directive);
        a.samples.consensus = model::consensusOf(demos);
        return a;
      },
      progress);
}

}  // namespace s2t::dlm::training
