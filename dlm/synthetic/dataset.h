#pragma once
// Datasets of (utterance, trajectory) pairs: sessions of a leader speaking
// and a driver driving, plus paraphrase augmentation, in a versioned binary file.
//
// Contract: generate() is a pure function of its DatasetConfig (seed
// included): the same config gives the same Dataset and, through
// serialize(), the same bytes on every platform. A training set uses the 14
// training leaders and 19 training drivers and adds K paraphrases per leader
// utterance (never containing a held-out word); a test set uses the 10 test
// leaders and 10 test drivers and, by default, no paraphrases. Sessions mimic
// the paper: the robot starts at a random pose in an area x area square, the
// leader has a hidden target and mixes target-seeking directives with others
// of every COMMANDS.md kind (sequences of two and three parts among them);
// every motion keeps the robot's nominal path in the area, lies within
// [min_distance, max_distance] per step, and ends within the horizon at the
// slowest driver with a 3-sigma subjective overshoot (worstCaseDuration() <=
// H dt, dt stretched for motions past 6 m by demoConfigFor()), so no
// trajectory is cut.
// Poses are robot-frame at the pose the command was given (m, rad), H per
// trajectory, the implicit origin excluded (dlm/demonstrator.h). Each base
// trajectory is stored once; its utterances reference it by index.
// The file format is dataset_file.h.
// generate() is single-threaded; Dataset is plain data.

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "dlm/synthetic/demonstrator.h"
#include "dlm/synthetic/directive.h"
#include "geometry/pose.h"

namespace s2t::dlm::synthetic {

/// Train: the training leaders and drivers, with paraphrases. Test: the held-out test set.
/// Blind: the test set's directives and drivers spoken by blindLeaders() (dlm/leader.h).
enum class Split : std::uint32_t { Train = 0, Test = 1, Blind = 2 };

/// What to generate. Use training() / testSet() for the paper-sized sets.
struct DatasetConfig {
  std::uint64_t seed = 1;
  Split split = Split::Train;
  int sessions = 680;          ///< sessions (paper: 680 training sessions)
  int pairs_per_session = 28;  ///< leader utterances per session
  int paraphrases = 30;        ///< K per leader utterance (0 for the test set)
  DemoConfig demo;             ///< H and dt
  double min_distance = 0.1;   ///< m, shortest translation asked for (COMMANDS.md's range)
  double max_distance = 12.0;  ///< m, longest translation asked for (COMMANDS.md's range)
  /// Share of translation distances drawn uniformly in [min_distance, max_distance]; the rest
  /// are drawn short-biased, as people ask (short moves are the common ones).
  double uniform_distance_share = 0.0;
  /// Share of the translations drawn that are a diagonal at an angle said in degrees ("3 m at
  /// 30 degrees to your right").
  double angled_share = 0.1;
  /// m, side of the square the robot works in: an open field twice the paper's 8 m room, so a
  /// 12 m walk fits from most poses and the data covers the whole range of magnitudes.
  double area = 16.0;

  /// >= 680 sessions, 19,040 base pairs, 590,240 pairs with K = 30.
  static DatasetConfig training(std::uint64_t seed);
  /// `config` (a training set) covering long moves and said angles more densely than people ask
  /// for them, so that a model is as sure of 11 m as of 3 m: translations reach 12.5 m (a guard
  /// band past COMMANDS.md's 12 m: its longest moves are not the edge of what a model learns),
  /// half are drawn uniformly in distance, the area is 20 m (where long moves in every direction
  /// fit), and a quarter are at an angle said in degrees. `dlm-dataset generate --long-coverage`;
  /// the shipped model learnt from it (docs/RESULTS.md, 2026-12-24).
  static DatasetConfig withLongCoverage(DatasetConfig config);
  /// 240 sessions, 6,720 pairs from 10 unseen leaders and 10 unseen drivers.
  static DatasetConfig testSet(std::uint64_t seed);
  /// testSet() spoken by the blind leaders: a check of phrasings no rule was written for.
  static DatasetConfig blindSet(std::uint64_t seed);
};

/// Sizes a config will produce, computed without generating.
struct DatasetPlan {
  int sessions = 0;
  int base_pairs = 0;   ///< trajectories, one per leader utterance
  int total_pairs = 0;  ///< utterances: base pairs x (1 + K)
  int leader_styles = 0;
  int driver_styles = 0;
};
DatasetPlan plan(const DatasetConfig& config);

struct Session {
  std::uint16_t leader = 0;  ///< index into Dataset::leaders
  std::uint16_t driver = 0;  ///< index into Dataset::drivers
  geometry::Pose2 start;     ///< in the area's frame
  std::uint32_t first_trajectory = 0;
  std::uint32_t trajectories = 0;
};

struct Trajectory {
  std::uint32_t session = 0;
  Directive directive;    ///< the label: what was asked (ground truth)
  int moving_poses = 0;   ///< poses before the padding (see Demonstration)
  geometry::Path2 poses;  ///< exactly H poses
};

struct Utterance {
  std::uint32_t trajectory = 0;  ///< index into Dataset::trajectories
  bool paraphrase = false;       ///< false: the leader's own words
  std::string text;
};

struct Dataset {
  Split split = Split::Train;
  std::uint64_t seed = 0;
  int horizon = 22;
  float time_step = 1.0f;
  std::vector<std::string> leaders;  ///< style names
  std::vector<std::string> drivers;
  std::vector<Session> sessions;
  std::vector<Trajectory> trajectories;
  std::vector<Utterance> utterances;
};

/// Generates the dataset; `progress` (if set) is called with the fraction done.
/// Throws std::invalid_argument for a config that cannot be met.
Dataset generate(const DatasetConfig& config, const std::function<void(double)>& progress = {});

}  // namespace s2t::dlm::synthetic
