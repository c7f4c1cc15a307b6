#include "dlm/synthetic/directive.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "geometry/pose.h"

namespace s2t::dlm::synthetic {
namespace {

using geometry::kPi;

double deg(double rad) {
  return rad * 180.0 / kPi;
}

Step translation(Action a, double d, Magnitude m) {
  if (!(d >= 0.0) || !std::isfinite(d))
    throw std::invalid_argument("dlm::synthetic::Step: distance must be finite and >= 0");
  Step s;
  s.action = a;
  s.magnitude = m;
  s.distance = d;
  return s;
}

}  // namespace

double travelBearing(const Step& s) {
  switch (s.action) {
    case Action::Forward:
      return 0.0;
    case Action::Left:
      return kPi / 2;
    case Action::Right:
      return -kPi / 2;
    default:
      return s.angle;  // Diagonal, Goal
  }
}

double vagueDistance(Magnitude m) {
  switch (m) {
    case Magnitude::Small:
      return 0.5;
    case Magnitude::Couple:
      return 2.0;
    case Magnitude::Few:
      return 3.0;
    case Magnitude::Unstated:
      return 1.0;
    default:
      throw std::invalid_argument("dlm::synthetic::vagueDistance: not a vague magnitude");
  }
}

double slightTurnAngle() {
  return 15.0 * kPi / 180.0;
}
double defaultTurnAngle() {
  return kPi / 2;
}

bool isTranslation(Action a) {
  return a == Action::Forward || a == Action::Backward || a == Action::Left || a == Action::Right ||
         a == Action::Diagonal || a == Action::Goal;
}

Step Step::forward(double d, Magnitude m) {
  return translation(Action::Forward, d, m);
}
Step Step::backward(double d, Magnitude m) {
  return translation(Action::Backward, d, m);
}
Step Step::left(double d, Magnitude m) {
  return translation(Action::Left, d, m);
}
Step Step::right(double d, Magnitude m) {
  return translation(Action::Right, d, m);
}

Step Step::undirected(double d) {
  Step s = forward(d);
  s.direction_stated = false;
  return s;
}

Step Step::vague(Action a, Magnitude m) {
  if (!isTranslation(a) || a == Action::Diagonal || a == Action::Goal)
    throw std::invalid_argument("dlm::synthetic::Step::vague: needs forward, backward, left or right");
  return translation(a, vagueDistance(m), m);
}

Step Step::diagonal(double d, double bearing, Magnitude m) {
  Step s = translation(Action::Diagonal, d, m);
  s.angle = geometry::wrapAngle(bearing);
  return s;
}

Step Step::turn(double signed_angle, Magnitude m) {
  Step s;
  s.action = Action::Turn;
  s.magnitude = m;
  const double sign = signed_angle < 0 ? -1.0 : 1.0;
  if (m == Magnitude::Slight)
    s.angle = sign * slightTurnAngle();
  else if (m == Magnitude::Unstated)
    s.angle = sign * defaultTurnAngle();
  else
    s.angle = signed_angle;
  return s;
}

Step Step::turnAround() {
  Step s;
  s.action = Action::TurnAround;
  s.magnitude = Magnitude::Unstated;
  s.angle = kPi;
  return s;
}

Step Step::stop() {
  Step s;
  s.magnitude = Magnitude::Unstated;
  return s;
}

Step Step::goal(double d, double bearing) {
  Step s = translation(Action::Goal, d, Magnitude::Stated);
  s.angle = geometry::wrapAngle(bearing);
  // wrapAngle maps -pi to +pi, so "behind" is always +pi: a consistent label.
  return s;
}

geometry::Pose2 finalPose(const Step& s) {
  switch (s.action) {
    case Action::Stop:
      return {};
    case Action::Backward:
      return {-s.distance, 0.0, 0.0};
    case Action::Turn:
      return {0.0, 0.0, s.angle};
    case Action::TurnAround:
      return {0.0, 0.0, kPi};
    default: {
      const double b = travelBearing(s);
      return {s.distance * std::cos(b), s.distance * std::sin(b), b};
    }
  }
}

geometry::Path2 poseChain(const Directive& d) {
  geometry::Path2 chain;
  geometry::Pose2 at;
  for (const Step& s : d.steps) {
    at = geometry::compose(at, finalPose(s));
    chain.push_back(at);
  }
  return chain;
}

geometry::Pose2 finalPose(const Directive& d) {
  const geometry::Path2 chain = poseChain(d);
  return chain.empty() ? geometry::Pose2{} : chain.back();
}

Directive directiveFromSpec(const std::string& spec) {
  Directive d;
  std::stringstream parts(spec);
  std::string part;
  while (std::getline(parts, part, ';')) {
    std::istringstream in(part);
    std::string word;
    if (!(in >> word)) continue;
    double a = 0, b = 0;
    const bool has_a = bool(in >> a);
    const bool has_b = has_a && bool(in >> b);
    auto need = [&](bool ok) {
      if (!ok) throw std::invalid_argument("dlm::synthetic::directiveFromSpec: cannot read '" + part + "'");
    };
    if (word == "forward")
      need(has_a), d.steps.push_back(Step::forward(a));
    else if (word == "backward")
      need(has_a), d.steps.push_back(Step::backward(a));
    else if (word == "left")
      need(has_a), d.steps.push_back(Step::left(a));
    else if (word == "right")
      need(has_a), d.steps.push_back(Step::right(a));
    else if (word == "diagonal")
      need(has_b), d.steps.push_back(Step::diagonal(a, b * kPi / 180));
    else if (word == "goal")
      need(has_b), d.steps.push_back(Step::goal(a, b * kPi / 180));
    else if (word == "turn")
      need(has_a), d.steps.push_back(Step::turn(a * kPi / 180));
    else if (word == "around")
      d.steps.push_back(Step::turnAround());
    else if (word == "stop")
      d.steps.push_back(Step::stop());
    else
      need(false);
  }
  if (d.steps.empty()) throw std::invalid_argument("dlm::synthetic::directiveFromSpec: empty spec");
  return d;
}

const char* actionName(Action a) {
  switch (a) {
    case Action::Stop:
      return "stop";
    case Action::Forward:
      return "forward";
    case Action::Backward:
      return "backward";
    case Action::Left:
      return "left";
    case Action::Right:
      return "right";
    case Action::Diagonal:
      return "diagonal";
    case Action::Turn:
      return "turn";
    case Action::TurnAround:
      return "turn_around";
    case Action::Goal:
      return "goal";
  }
  return "?";
}

const char* magnitudeName(Magnitude m) {
  switch (m) {
    case Magnitude::Stated:
      return "stated";
    case Magnitude::Unstated:
      return "unstated";
    case Magnitude::Small:
      return "small";
    case Magnitude::Slight:
      return "slight";
    case Magnitude::Couple:
      return "couple";
    case Magnitude::Few:
      return "few";
  }
  return "?";
}

std::string describe(const Directive& d) {
  std::string out;
  char buf[96];
  for (const Step& s : d.steps) {
    if (!out.empty()) out += "; ";
    if (s.action == Action::Turn) {
      std::snprintf(buf, sizeof buf, "turn %+.1f deg", deg(s.angle));
    } else if (s.action == Action::Diagonal || s.action == Action::Goal) {
      std::snprintf(buf, sizeof buf, "%s %.2f m at %+.1f deg", actionName(s.action), s.distance, deg(s.angle));
    } else if (isTranslation(s.action)) {
      std::snprintf(buf, sizeof buf, "%s %.2f m", actionName(s.action), s.distance);
    } else {
      std::snprintf(buf, sizeof buf, "%s", actionName(s.action));
    }
    out += buf;
    if (s.magnitude != Magnitude::Stated && s.action != Action::Stop && s.action != Action::TurnAround) {
      out += " (";
      out += magnitudeName(s.magnitude);
      out += ")";
    }
    if (!s.direction_stated) out += " (no direction)";
  }
  return out;
}

}  // namespace s2t::dlm::synthetic
