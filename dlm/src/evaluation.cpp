#include "dlm/evaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace s2t::dlm {

namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(q * v.size())))];
}

}  // namespace

maps::Path2 holdToHorizon(const maps::Path2& trajectory, std::size_t horizon) {
  maps::Path2 out(trajectory.begin(), trajectory.begin() + std::min(trajectory.size(), horizon));
  const maps::Pose2 last = out.empty() ? maps::Pose2{} : out.back();
  out.resize(horizon, last);
  return out;
}

EvaluationResult evaluate(const DirectiveModel& model, const Dataset& test, const EvaluationOptions& o,
                          const std::function<void(double)>& progress) {
  std::vector<std::size_t> picks;
  for (std::size_t i = 0; i < test.utterances.size(); i += std::max<std::size_t>(o.stride, 1)) {
    if (o.limit && picks.size() >= o.limit) break;
    picks.push_back(i);
  }
  EvaluationResult r;
  std::vector<double> times, finals;
  double rmse_sum = 0, maoe_sum = 0;
  std::size_t successes = 0;
  for (std::size_t n = 0; n < picks.size(); ++n) {
    const Utterance& u = test.utterances[picks[n]];
    const Trajectory& truth = test.trajectories[u.trajectory];
    const std::string text = o.corruption ? corrupt(u.text, *o.corruption, o.seed + picks[n]).text : u.text;
    SampleOptions sampling = o.sampling;
    sampling.seed = o.seed + picks[n];
    const auto start = std::chrono::steady_clock::now();
    const MotionSamples m = model.sample(text, sampling);
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (!m.ok()) ++r.refused;

    const maps::Path2 ours = holdToHorizon(m.consensus, truth.poses.size());
    const maps::Pose2 goal = finalPose(truth.directive);
    const double final_error = maps::distance(ours.back(), goal);
    finals.push_back(final_error);
    const bool success = final_error <= o.success_radius;
    successes += success;
    double se = 0, ae = 0;
    for (std::size_t i = 0; i < ours.size(); ++i) {
      se += std::pow(maps::distance(ours[i], truth.poses[i]), 2);
      ae += std::abs(maps::wrapAngle(ours[i].theta - truth.poses[i].theta));
    }
    const double rmse = std::sqrt(se / ours.size()), maoe = ae / ours.size();  // m, rad
    rmse_sum += rmse;
    maoe_sum += maoe;
    r.per_command.push_back(
        {picks[n], text, m.standardized, goal, ours.back(), final_error, success, 100.0 * rmse, maoe * 180.0 / M_PI});
    if (progress) progress(double(n + 1) / picks.size());
  }
  r.commands = picks.size();
  if (r.commands == 0) return r;
  r.success_rate = double(successes) / r.commands;
  r.rmse_cm = 100.0 * rmse_sum / r.commands;
  r.maoe_deg = maoe_sum / r.commands * 180.0 / M_PI;
  r.median_final_error_cm = 100.0 * percentile(finals, 0.5);
  r.median_inference_ms = percentile(times, 0.5);
  r.p95_inference_ms = percentile(times, 0.95);
  return r;
}

}  // namespace s2t::dlm
