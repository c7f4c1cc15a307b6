#pragma once
// How a guided session's robot drives a plan (session.h): as planned (the
// path itself, optionally with the old end-drift model), or as a robot does
// it: a unicycle base at a fixed control rate (unicycle_robot.h) following
// the plan with Kanayama's tracking law (path_tracker.h) from a noisy pose
// estimate (localization.h), every step of the true motion checked by FCL,
// and the rest of the directive re-planned from the estimate with the same
// DLM prior re-anchored (planning/reanchor.h) when the robot strays from the
// path, when it comes closer to an obstacle than the plan did, or when the
// map (growing with a range sensor's scans, maps/range_sensor.h) puts an
// obstacle near what is left of the path. A collision monitor brakes the
// base before a command would bring its body nearer an obstacle than a few
// centimetres, reading the body's clearance as its range sensor sees it (no
// estimate error) and allowing for the drift the base has shown
// (approach_observer.h); the robot then re-plans from where it stands. The robot's plans
// keep their goals three sigma of its estimate's error off obstacles
// (planning::PlannerOptions::goal_clearance: at least that, whatever lower value
// SessionOptions::plan holds).
//
// The noise defaults are a real base's order of magnitude (the figures the
// driving issue measures with): 5 cm and 3 degrees per second of driving,
// localisation 2 cm and 1 degree. Plan with the differential-drive projection
// (constraints::Kinematics::kDifferentialDrive in SessionOptions::plan) when
// the robot drives as a unicycle: a holonomic plan's sideways steps become
// turns the plan never checked (measured: 7 of 8 sessions collided in the
// three-obstacle trial with holonomic plans, 1 of 8 with differential ones).
//
// Units: metres, radians (degrees where a name says so), seconds, Hz.
// Plain data.

#include "guidance/collision_monitor.h"
#include "guidance/localization.h"
#include "guidance/path_tracker.h"
#include "guidance/unicycle_robot.h"
#include "maps/range_sensor.h"

namespace s2t::guidance {

enum class Execution {
  kAsPlanned,  ///< the robot is where the plan says (plus SessionOptions::tracking_noise's end drift)
  kRobot,      ///< the unicycle, the tracker, the noise, the sensor and re-planning below
};

struct ExecutionOptions {
  Execution mode = Execution::kAsPlanned;
  double control_hz = 20.0;  ///< the base's and the tracker's rate
  RobotLimits limits;        ///< the base
  ActuationNoise actuation;  ///< how the base strays from its commands
  LocalizationNoise localization;
  TrackerOptions tracker;         ///< its speed and turn rate are SessionOptions::speed and turn_rate
  bool replan = true;             ///< false: the robot follows its first plan to the end (or into an obstacle)
  double check_hz = 5.0;          ///< how often the sensor scans and the re-plan conditions are checked
  double stray_distance = 0.25;   ///< m from the nearest pose of the path that counts as straying
  double clearance_slack = 0.05;  ///< m under the plan's own clearance (or the margin) that triggers a re-plan
  int max_replans = 20;           ///< per leg; then the robot carries on with what it has
  bool sense = true;              ///< scan with the range sensor (matters when the map is not the world)
  maps::RangeSensorOptions sensor;
  double surface_depth = 0.3;    ///< m each seen surface is assumed deep (maps::integrateScan)
  double max_overtime_s = 30.0;  ///< s past the plan's own duration after which a leg is given up
  /// Brakes the robot before a command would bring its body too near an obstacle of its map
  /// (collision_monitor.h); the robot then re-plans from where it stands.
  CollisionMonitorOptions monitor;
  int max_stops = 3;  ///< monitor stops per leg; one more ends the leg where the robot stands
};

}  // namespace s2t::guidance
