#include "constraints/trajectory_projection.h"

#include <algorithm>
#include <cmath>
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpJournalist.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "constraints/knot_path.h"
#include "constraints/src/dense_projection_nlp.h"
#include "constraints/src/knot_arc.h"
#include "constraints/src/knot_projection_nlp.h"

namespace s2t::constraints {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// The fewest knot spans of a differential-drive path (projectKnots says why).
constexpr double kLeastArcSpans = 3.0;

// Ipopt's constr_viol_tol, and so what "feasible" means for a last iterate (m: clearance rows
// and sideways motion alike).
constexpr double kViolationTolerance = detail::KnotProjectionNlp::kFeasible;

// MUMPS keeps global state: one solve at a time in the whole process.
std::mutex& solveMutex() {
  static std::mutex m;
  return m;
}

// Combined length fractions (translation + body_radius * rotation) of a path.
std::vector<double> lengthFractions(const geometry::Path2& path, double body_radius) {
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i)
    s[i] =
        s[i - 1] + geometry::distance(path[i - 1], path[i]) + body_radius * std::abs(path[i].theta - path[i - 1].theta);
  const double total = s.empty() ? 0.0 : s.back();
  for (std::size_t i = 0; i < s.size(); ++i)
    s[i] = total > 0 ? s[i] / total : (s.size() > 1 ? double(i) / double(s.size() - 1) : 0.0);
  return s;
}

double combinedLength(const geometry::Path2& path, double body_radius) {
  double s = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    s += geometry::distance(path[i - 1], path[i]) + body_radius * std::abs(path[i].theta - path[i - 1].theta);
  return s;
}

// Collects Ipopt's output, to read the derivative checker's verdict.
class StringJournal : public Ipopt::Journal {
 public:
  StringJournal() : Ipopt::Journal("s2t-string", Ipopt::J_ITERSUMMARY) {}
  std::string text;

 protected:
  void PrintImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* str) override { text += str; }
  void PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* fmt, va_list ap) override {
    char buffer[1024];
    std::vsnprintf(buffer, sizeof buffer, fmt, ap);
    text += buffer;
  }
  void FlushBufferImpl() override {}
};

bool allFinite(const geometry::Path2& path) {
  for (const auto& p : path)
    if (!geometry::isFinite(p)) return false;
  return true;
}

ProjectionStatus statusOf(Ipopt::ApplicationReturnStatus s, bool cancelled) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return ProjectionStatus::kSolved;
    case Ipopt::Solved_To_Acceptable_Level:
      return ProjectionStatus::kAcceptable;
    case Ipopt::Maximum_Iterations_Exceeded:
      return ProjectionStatus::kMaxIterations;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return ProjectionStatus::kTimedOut;
    case Ipopt::Infeasible_Problem_Detected:
      return ProjectionStatus::kInfeasible;
    case Ipopt::User_Requested_Stop:
      return cancelled ? ProjectionStatus::kCancelled : ProjectionStatus::kTimedOut;
    default:
      return ProjectionStatus::kFailed;
  }
}

// One Ipopt solve of either problem, with the projection's settings.
struct IpoptRun {
  bool initialised = false;
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  int iterations = 0;
  bool derivative_test_passed = false;
};

IpoptRun runIpopt(const Ipopt::SmartPtr<Ipopt::TNLP>& nlp, const ProjectionOptions& options, int max_iterations,
                  bool derivative_test, bool knot_problem) {
  IpoptRun run;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(/*create_console_out=*/false);
  if (options.limited_memory_hessian) app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetIntegerValue("max_iter", max_iterations);
  app->Options()->SetNumericValue("tol", options.tolerance);
  app->Options()->SetNumericValue("acceptable_tol", 1e-4);
  app->Options()->SetNumericValue("constr_viol_tol", kViolationTolerance);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  if (knot_problem) {
    // Measured on bench_planner's obstacle scenarios: MUMPS's per-call cost dominates these small
    // solves, so the fewer linear solves per iteration the better: the monotone barrier update
    // (no quality-function probing), no forced refinement step, no second-order corrections.
    app->Options()->SetStringValue("mu_strategy", "monotone");
    app->Options()->SetIntegerValue("min_refinement_steps", 0);
    app->Options()->SetIntegerValue("max_soc", 0);
    // MUMPS's ordering: approximate minimum degree instead of its automatic choice (METIS or
    // SCOTCH here). The same iterates; on the three-obstacle scenario's sequence (46
    // iterations, a 753-row KKT system) 15-20 % less Ipopt time, measured alternating.
    app->Options()->SetIntegerValue("mumps_pivot_order", 0);
    // MUMPS's workspace: 5 % over its estimate instead of Ipopt's 1000 %. The 11x buffer was
    // allocated (mmap) and released at every factorization, and its page faults were a third
    // of the solve's wall time (sys time in print_timing_statistics); 25-34 % less Ipopt time on
    // the obstacle scenarios, the same iterates, measured alternating. Should the estimate be
    // short, Ipopt raises the percentage and factorizes again (MUMPS's error -9).
    app->Options()->SetIntegerValue("mumps_mem_percent", 5);
  }
  Ipopt::SmartPtr<StringJournal> journal;
  if (derivative_test) {
    app->Options()->SetStringValue("derivative_test", "first-order");
    app->Options()->SetNumericValue("derivative_test_perturbation", 1e-7);
    journal = new StringJournal();
    app->Jnlst()->AddJournal(Ipopt::GetRawPtr(journal));
  }
  // "": no options file. Ipopt's default reads ./ipopt.opt, so a stray file in the folder a
  // process started in would change every plan it makes.
  if (app->Initialize("") != Ipopt::Solve_Succeeded) return run;
  run.initialised = true;
  run.status = app->OptimizeTNLP(nlp);
  if (Ipopt::IsValid(app->Statistics())) run.iterations = app->Statistics()->IterationCount();
  if (Ipopt::IsValid(journal))
    run.derivative_test_passed = journal->text.find("No errors detected by derivative checker") != std::string::npos;
  return run;
}

}  // namespace

TrajectoryProjection::TrajectoryProjection(std::shared_ptr<const FootprintClearance> clearance)
    : clearance_(std::move(clearance)) {
  if (!clearance_) throw std::invalid_argument("trajectory projection: no clearance");
}

ProjectionResult TrajectoryProjection::project(const geometry::Path2& wrapped_prior,
                                               const geometry::Path2& initial_guess,
                                               const ProjectionOptions& options) const {
  ProjectionResult result;
  const geometry::Path2 prior = unwrapHeadings(wrapped_prior);
  if (prior.size() < 2 || !allFinite(prior) || !allFinite(initial_guess)) {
    result.status = ProjectionStatus::kBadInput;
    result.message = "the prior needs at least 2 finite poses and the guess finite poses";
    return result;
  }
  const auto finite = [](double m) { return std::isfinite(m); };
  if (!std::isfinite(options.margin) || (!options.margins.empty() && options.margins.size() != prior.size()) ||
      !std::all_of(options.margins.begin(), options.margins.end(), finite)) {
    result.status = ProjectionStatus::kBadInput;
    result.message = "the margin must be finite, and the per-pose margins one finite value per prior pose";
    return result;
  }
  const double radius = clearance_->footprint().boundingRadius();
  const geometry::Path2 guess = initial_guess.size() >= 2 ? alignToPrior(initial_guess, prior, radius) : prior;

  // Solves are serialised (MUMPS is not thread-safe): wait first, so that time_limit_s, which the
  // problem's clock measures from its construction, is the solve's own time and not the queue's
  // (a plan waiting on another thread's solve would otherwise be cut short, and differ).
  std::lock_guard<std::mutex> lock(solveMutex());
  if (options.variables == ProjectionVariables::kDensePoses) {
    Ipopt::SmartPtr<detail::DenseProjectionNlp> nlp =
        new detail::DenseProjectionNlp(*clearance_, prior, guess, options);
    const IpoptRun run =
        runIpopt(Ipopt::GetRawPtr(nlp), options, options.max_iterations, options.derivative_test, false);
    if (!run.initialised) {
      result.message = "Ipopt failed to initialise";
      return result;
    }
    result.status = statusOf(run.status, nlp->stop.by_cancel);
    result.iterations = run.iterations;
    result.derivative_test_passed = run.derivative_test_passed;
    result.variables = 3 * static_cast<int>(prior.size());
    result.constrained_poses = static_cast<int>(prior.size()) - 2;
    result.clearance_rows = result.constrained_poses * static_cast<int>(clearance_->footprint().circles().size());
    result.rounds = 1;
    result.path = nlp->solution.empty() ? guess : nlp->solution;
    result.objective = nlp->objective;
    result.feasible = !nlp->solution.empty() && nlp->violation <= kViolationTolerance;
  } else if (!projectKnots(prior, guess, options, result)) {
    return result;
  }
  result.message = toString(result.status) + (result.message.empty() ? "" : ": " + result.message);

  result.min_clearance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i + 1 < result.path.size(); ++i)
    result.min_clearance = std::min(result.min_clearance, clearance_->clearance(result.path[i]));
  for (std::size_t i = 0; i + 1 < result.path.size(); ++i) {
    const geometry::Pose2 &a = result.path[i], &b = result.path[i + 1];
    const double mid = 0.5 * (a.theta + b.theta);
    result.max_lateral =
        std::max(result.max_lateral, std::abs(-(b.x - a.x) * std::sin(mid) + (b.y - a.y) * std::cos(mid)));
  }
  return result;
}

namespace {

// The start of the knot problem: the prior where it keeps its margin (the answer there is the
// prior, or near it), and the collision-free guess where the prior crosses an obstacle. Each
// stretch of prior poses below margin + 0.05 m, widened by `blend` poses each side, takes the
// stretch of the guess between its poses nearest the widened ends (the guess is time-aligned
// only by length fractions, which a detour shifts), blended in and out over the widening.
geometry::Path2 seedFrom(const geometry::Path2& prior, const geometry::Path2& guess, const std::vector<double>& margins,
                         const FootprintClearance& clearance, std::size_t blend) {
  const std::size_t n = prior.size();
  std::vector<char> blocked(n, 0);
  bool any = false;
  for (std::size_t i = 1; i + 1 < n; ++i) any |= (blocked[i] = clearance.clearance(prior[i]) < margins[i] + 0.05);
  if (!any) return prior;
  geometry::Path2 seed = prior;
  const auto nearest = [&](const geometry::Pose2& p, std::size_t from) {
    std::size_t best = from;
    for (std::size_t k = from; k < n; ++k)
      if (geometry::distance(guess[k], p) < geometry::distance(guess[best], p)) best = k;
    return best;
  };
  std::size_t guess_from = 0;
  for (std::size_t a = 1; a + 1 < n;) {
    if (!blocked[a]) {
      ++a;
      continue;
    }
    std::size_t b = a;
    while (b + 2 < n && blocked[b + 1]) ++b;
    // Widen, and merge with the next stretch when the widenings meet.
    std::size_t lo = a > blend ? a - blend : 0, hi = std::min(n - 1, b + blend);
    for (std::size_t k = b + 1; k < n - 1 && k <= hi + blend; ++k)
      if (blocked[k]) {
        b = k;
        hi = std::min(n - 1, b + blend);
      }
    const std::size_t ga = nearest(prior[lo], guess_from), gb = std::max(ga, nearest(prior[hi], ga));
    for (std::size_t i = lo; i <= hi; ++i) {
      const double u = hi > lo ? double(i - lo) / double(hi - lo) : 0.0;
      const double at = ga + u * double(gb - ga);
      const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(at), n - 2);
      const geometry::Pose2 g = geometry::interpolate(guess[k], guess[k + 1], std::clamp(at - double(k), 0.0, 1.0));
      // w: 1 over the blocked stretch, a smoothstep down to 0 at the widened ends.
      double w = 1.0;
      if (i < a) w = double(i - lo) / double(a - lo);
      if (i > b) w = double(hi - i) / double(hi - b);
      w = w * w * (3 - 2 * w);
      seed[i] = {prior[i].x + w * (g.x - prior[i].x), prior[i].y + w * (g.y - prior[i].y),
                 prior[i].theta + w * (g.theta - prior[i].theta)};
    }
    guess_from = gb;
    a = hi + 1;
  }
  return seed;
}

}  // namespace

// The knot problem, solved in rounds: clearance rows first at the dense poses near an obstacle
// (the prior's or the start's clearance within constraint_band of the margin); after a solve,
// any other dense pose below its margin joins them, and the problem is solved again from the
// answer. False when Ipopt could not start (result says so).
bool TrajectoryProjection::projectKnots(const geometry::Path2& prior, const geometry::Path2& guess,
                                        const ProjectionOptions& options, ProjectionResult& result) const {
  const std::size_t n = prior.size();
  const double radius = clearance_->footprint().boundingRadius();
  // Two poses are joined by one arc only when the chord between them follows their mean heading,
  // so a differential-drive path needs free knots between its fixed ends: at least 3 spans (a
  // biarc joins any two poses; one more span leaves room to bend round an obstacle).
  const bool arcs = options.kinematics == Kinematics::kDifferentialDrive;
  double knot_spacing = arcs ? options.arc_knot_spacing : options.knot_spacing;
  if (arcs && knot_spacing > 0 && std::isfinite(knot_spacing))
    knot_spacing = std::min(knot_spacing, combinedLength(prior, radius) / kLeastArcSpans);
  const KnotPath knots(prior, knot_spacing, radius);
  const std::vector<double> margins =
      options.margins.empty() ? std::vector<double>(n, options.margin) : options.margins;
  // One clock over all rounds: the time limit becomes a deadline.
  ProjectionOptions o = options;
  if (std::isfinite(options.time_limit_s)) {
    const auto limit =
        std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                               std::chrono::duration<double>(options.time_limit_s));
    o.deadline = options.deadline ? std::min(*options.deadline, limit) : limit;
    o.time_limit_s = std::numeric_limits<double>::infinity();
  }
  // Two knot spacings in dense poses (clamped: a spacing that is not finite makes every pose a knot).
  const double poses_per_metre = double(n - 1) / std::max(1e-9, combinedLength(prior, radius));
  const double spacing = knot_spacing > 0 && std::isfinite(knot_spacing) ? knot_spacing : 0.0;
  const std::size_t blend =
      static_cast<std::size_t>(std::clamp(std::round(2 * spacing * poses_per_metre), 1.0, double(n)));
  geometry::Path2 start =
      knots.knotsOf(options.seed_from_prior ? seedFrom(prior, guess, margins, *clearance_, blend) : guess);
  start.front() = prior.front();
  start.back() = prior.back();
  // Differential drive drives each span's arc, holonomic bases its chord.
  const auto expand = [&](const geometry::Path2& k) {
    return options.kinematics == Kinematics::kDifferentialDrive ? detail::expandOnArcs(knots, k) : knots.expand(k);
  };
  geometry::Path2 path = expand(start);
  // rows[i * C + c]: circle c of dense pose i has a row. Only the circles near an obstacle: the
  // far end of a body beside a wall adds nothing but rows to factorize.
  const std::size_t circles = clearance_->footprint().circles().size();
  std::vector<char> rows(n * circles, 0);
  for (std::size_t i = 1; i + 1 < n; ++i)
    for (std::size_t c = 0; c < circles; ++c)
      rows[i * circles + c] = std::min(clearance_->circleClearance(prior[i], c),
                                       clearance_->circleClearance(path[i], c)) < margins[i] + options.constraint_band;
  result.variables = 3 * static_cast<int>(knots.knots());
  int left = std::max(0, options.max_iterations);
  double violation = std::numeric_limits<double>::infinity();  // the last solve's last iterate's
  for (int round = 0; round < std::max(1, options.max_rounds); ++round) {
    std::vector<detail::ClearanceRow> constrained;
    for (std::size_t i = 1; i + 1 < n; ++i)
      for (std::size_t c = 0; c < circles; ++c)
        if (rows[i * circles + c]) constrained.push_back({i, c});
    Ipopt::SmartPtr<detail::KnotProjectionNlp> nlp =
        new detail::KnotProjectionNlp(*clearance_, knots, prior, start, margins, constrained, o);
    const IpoptRun run = runIpopt(Ipopt::GetRawPtr(nlp), o, left, options.derivative_test && round == 0, true);
    if (!run.initialised) {
      result.message = "Ipopt failed to initialise";
      return false;
    }
    ++result.rounds;
    result.iterations += run.iterations;
    result.clearance_rows = static_cast<int>(constrained.size());
    result.constrained_poses = 0;
    for (std::size_t r = 0; r < constrained.size(); ++r)
      result.constrained_poses += r == 0 || constrained[r].pose != constrained[r - 1].pose;
    if (round == 0) result.derivative_test_passed = run.derivative_test_passed;
    left -= run.iterations;
    result.status = nlp->stalled && run.status == Ipopt::User_Requested_Stop
                        ? ProjectionStatus::kAcceptable
                        : statusOf(run.status, nlp->stop.by_cancel);
    if (!nlp->solution.empty()) {
      start = nlp->solution;
      result.objective = nlp->objective;
      violation = nlp->violation;
    }
    path = expand(start);
    if (!result.ok()) break;
    // Ipopt holds its rows to constr_viol_tol; a circle without a row must be as good. It joins,
    // with the same circle of the poses either side.
    bool added = false;
    for (std::size_t i = 1; i + 1 < n; ++i)
      for (std::size_t c = 0; c < circles; ++c)
        if (!rows[i * circles + c] && clearance_->circleClearance(path[i], c) < margins[i] - 1e-5) {
          for (std::size_t k = std::max<std::size_t>(1, i - 1); k <= std::min(n - 2, i + 1); ++k)
            rows[k * circles + c] = 1;
          added = true;
        }
    if (!added) break;
    if (round + 1 == std::max(1, options.max_rounds)) {
      result.status = ProjectionStatus::kFailed;
      result.message = "a dense pose is below its margin after the last round";
    } else if (left <= 0) {
      result.status = ProjectionStatus::kMaxIterations;
      break;
    }
  }
  result.path = path;
  // Feasible: the rows held, and so does every dense pose without rows.
  result.feasible = violation <= kViolationTolerance;
  for (std::size_t i = 1; result.feasible && i + 1 < n; ++i)
    result.feasible = clearance_->clearance(path[i]) >= margins[i] - kViolationTolerance;
  return true;
}

geometry::Path2 alignToPrior(const geometry::Path2& guess, const geometry::Path2& prior, double body_radius) {
  if (guess.empty()) return prior;
  const std::vector<double> sp = lengthFractions(prior, body_radius), sg = lengthFractions(guess, body_radius);
  geometry::Path2 out(prior.size());
  std::size_t j = 0;
  for (std::size_t i = 0; i < prior.size(); ++i) {
    while (j + 2 < guess.size() && sg[j + 1] < sp[i]) ++j;
    geometry::Pose2 p = guess[j];
    if (j + 1 < guess.size()) {
      const double span = sg[j + 1] - sg[j];
      const double t = span > 0 ? std::clamp((sp[i] - sg[j]) / span, 0.0, 1.0) : 0.0;
      p = geometry::interpolate(guess[j], guess[j + 1], t);
    }
    // OMPL wraps headings; the prior's are continuous: take the branch nearest the prior.
    p.theta = prior[i].theta + geometry::wrapAngle(p.theta - prior[i].theta);
    out[i] = p;
  }
  return out;
}

std::string toString(ProjectionStatus status) {
  switch (status) {
    case ProjectionStatus::kSolved:
      return "solved";
    case ProjectionStatus::kAcceptable:
      return "acceptable";
    case ProjectionStatus::kMaxIterations:
      return "max iterations";
    case ProjectionStatus::kTimedOut:
      return "timed out";
    case ProjectionStatus::kCancelled:
      return "cancelled";
    case ProjectionStatus::kInfeasible:
      return "infeasible";
    case ProjectionStatus::kBadInput:
      return "bad input";
    case ProjectionStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

}  // namespace s2t::constraints
