#include "text.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "mortar/plan/motion.hpp"

namespace mortar::robot_program::internal {

std::string fixed(double v, int decimals) {
  const double unit = std::pow(10.0, -decimals);
  if (std::abs(v) < unit / 2) v = 0.0;  // no "-0.0000"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

bool has_non_ascii(std::string_view text) {
  return std::any_of(text.begin(), text.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 || u > 0x7e;
  });
}

std::string ascii(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto u = static_cast<unsigned char>(text[i]);
    if (u == '\n' || u == '\r' || u == '\t') {
      out += ' ';
    } else if (u < 0x20 || u == 0x7f) {
      out += '?';
    } else if (u >= 0x80) {
      // One '?' per UTF-8 character: skip its continuation bytes.
      out += '?';
      while (i + 1 < text.size() && (static_cast<unsigned char>(text[i + 1]) & 0xC0) == 0x80) ++i;
    } else {
      out += static_cast<char>(u);
    }
  }
  return out;
}

std::string stem(std::string_view path) {
  const std::size_t slash = path.find_last_of("/\\");
  if (slash != std::string_view::npos) path.remove_prefix(slash + 1);
  const std::size_t dot = path.rfind('.');
  if (dot != std::string_view::npos && dot > 0) path = path.substr(0, dot);
  return std::string(path);
}

namespace {

bool name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

// KRL words a program may not be called.
constexpr std::string_view kReserved[] = {
    "DEF", "END", "DEFDAT", "ENDDAT", "DEFFCT", "ENDFCT", "PTP", "LIN", "CIRC", "WAIT", "IF",
    "THEN", "ELSE", "ENDIF", "FOR", "ENDFOR", "LOOP", "ENDLOOP", "WHILE", "ENDWHILE", "REPEAT",
    "UNTIL", "SWITCH", "CASE", "DEFAULT", "ENDSWITCH", "GOTO", "HALT", "EXIT", "RETURN", "DECL",
    "GLOBAL", "PUBLIC", "INTERRUPT", "TRIGGER", "SIGNAL", "STRUC", "ENUM", "CONTINUE", "BRAKE"};

}  // namespace

std::string krl_name_from(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (out.size() >= kKrlNameLimit) break;
    out += name_char(c) ? static_cast<char>(std::tolower(static_cast<unsigned char>(c))) : '_';
  }
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0])) != 0) {
    out = ("p_" + out).substr(0, kKrlNameLimit);
  }
  if (!krl_name_problem(out).empty()) out = ("p_" + out).substr(0, kKrlNameLimit);
  return out;
}

std::string krl_name_problem(std::string_view name) {
  if (name.empty()) return "it is empty";
  if (name.size() > kKrlNameLimit) {
    return "it has " + std::to_string(name.size()) + " characters and KRL names hold at most " +
           std::to_string(kKrlNameLimit);
  }
  if (std::isdigit(static_cast<unsigned char>(name[0])) != 0) return "KRL names cannot start with a digit";
  for (char c : name) {
    if (!name_char(c)) {
      return std::string("it contains '") + (static_cast<unsigned char>(c) < 0x80 ? std::string(1, c) : "a non-ASCII character") +
             "', and KRL names hold only letters, digits and '_'";
    }
  }
  std::string upper(name);
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (std::string_view w : kReserved) {
    if (upper == w) return "it is a KRL keyword";
  }
  return "";
}

std::string identifier_problem(std::string_view name, std::size_t limit, std::string_view language) {
  const std::string lang(language);
  if (name.empty()) return "it is empty";
  if (limit > 0 && name.size() > limit) {
    return "it has " + std::to_string(name.size()) + " characters and " + lang + " names hold at most " +
           std::to_string(limit);
  }
  if (std::isalpha(static_cast<unsigned char>(name[0])) == 0) return lang + " names start with a letter";
  for (char c : name) {
    if (!name_char(c)) {
      return std::string("it contains '") + (static_cast<unsigned char>(c) < 0x80 ? std::string(1, c) : "a non-ASCII character") +
             "', and " + lang + " names hold only letters, digits and '_'";
    }
  }
  return "";
}

std::string to_string(MoveKind k) { return k == MoveKind::kPtp ? "PTP" : "LIN"; }

std::vector<Move> moves_of(const session::Plan& plan) {
  std::vector<Move> out;
  out.reserve(plan.motions.size());
  for (std::size_t i = 0; i < plan.motions.size(); ++i) {
    const plan::Step step = plan.motions[i].step;
    Move m;
    m.index = i;
    m.kind = step == plan::Step::kTransfer || step == plan::Step::kApproach ? MoveKind::kPtp : MoveKind::kLin;
    // Passing points: above the pick, before and after the grasp (C_DIS on a PTP is the
    // CP-style blend KSS allows between PTP and LIN). Everything else is an exact stop, and
    // the gripper acts at the grasp and the release.
    m.blended = step == plan::Step::kApproach || step == plan::Step::kLift;
    m.gripper_after = step == plan::Step::kGrasp || step == plan::Step::kRelease;
    out.push_back(m);
  }
  return out;
}

// The trajectory segments a keyframe's step ends: the last of its placement of these kinds.
bool segment_ends_step(execute::SegmentKind k, plan::Step step) {
  using K = execute::SegmentKind;
  switch (step) {
    case plan::Step::kApproach: return k == K::kApproach;
    case plan::Step::kDescend: return k == K::kDescend;
    case plan::Step::kGrasp: return k == K::kGrasp;
    case plan::Step::kLift: return k == K::kLift;
    case plan::Step::kTransfer: return k == K::kTransfer || k == K::kPlace;
    case plan::Step::kRelease: return k == K::kRelease;
  }
  return false;
}

ProgramPoints program_points(const ExportInput& in) {
  const session::Plan& plan = *in.plan;
  ProgramPoints out;
  if (plan.trajectory.empty()) {
    for (const Move& mv : moves_of(plan)) {
      const plan::Motion& m = plan.motions[mv.index];
      ProgramPoint p;
      p.name = point_name(mv.index);
      p.kind = mv.kind;
      p.blended = mv.blended;
      p.gripper_after = mv.gripper_after;
      p.gripper_closed = m.gripper_closed;
      p.placement = static_cast<int>(mv.index / 6);
      p.object = m.object;
      p.step = plan::to_string(m.step);
      p.keyframe = static_cast<int>(mv.index);
      p.joints = m.joints;
      p.X_W_tcp = m.X_W_tcp;
      out.points.push_back(std::move(p));
    }
    return out;
  }
  out.follows_trajectory = true;
  const robot::Arm arm = in.arm();
  const auto& segments = plan.trajectory.segments;
  std::size_t named = 0;
  for (std::size_t j = 0; j < segments.size(); ++j) {
    const execute::Segment& s = segments[j];
    if (s.path.empty()) continue;
    ProgramPoint p;
    const bool dwell = s.path.size() == 1;
    p.kind = s.cartesian || dwell ? MoveKind::kLin : MoveKind::kPtp;
    // The gripper acts at the grasp and the release, and where the arm stops before a pick for
    // the jaws to open to the width it needs (a dwell of the approach).
    p.gripper_after = s.kind == execute::SegmentKind::kGrasp || s.kind == execute::SegmentKind::kRelease ||
                      (dwell && s.kind == execute::SegmentKind::kApproach);
    p.gripper_closed = s.gripper_closed;
    if (s.jaw_opening > 0.0 && s.jaw_opening < in.robot.gripper.max_opening) p.jaw_gap = 2.0 * s.jaw_opening;
    p.home = s.kind == execute::SegmentKind::kHome && !s.cartesian && j + 1 == segments.size();
    p.placement = s.kind == execute::SegmentKind::kHome ? -1 : s.placement;
    p.object = s.kind == execute::SegmentKind::kHome ? "" : s.object;
    p.step = execute::to_string(s.kind);
    p.joints = s.target;
    p.X_W_tcp = arm.tcp_pose(p.joints);
    p.blended = s.blend > 0.0;
    p.blend = s.blend;
    p.max_tcp_speed = s.max_tcp_speed;
    p.zone = s.zone;
    p.name = p.home ? std::string(kHomeName) : point_name(named++);
    out.points.push_back(std::move(p));
  }
  // Which point each keyframe stands at: the last segment of its placement that ends its step.
  for (std::size_t i = 0; i < plan.motions.size(); ++i) {
    const plan::Motion& m = plan.motions[i];
    std::size_t k = 0, at = out.points.size();
    for (const execute::Segment& s : segments) {
      if (s.path.empty()) continue;
      if (s.object == m.object && s.kind != execute::SegmentKind::kHome && segment_ends_step(s.kind, m.step)) at = k;
      ++k;
    }
    if (at < out.points.size()) out.points[at].keyframe = static_cast<int>(i);
  }
  return out;
}

std::string gripper_words(const ProgramPoint& p) {
  std::string out = p.gripper_closed ? "close the gripper" : "open the gripper";
  if (p.jaw_gap > 0.0) {
    char gap[32];
    std::snprintf(gap, sizeof gap, "%.1f", p.jaw_gap * 1000.0);
    out += std::string(p.gripper_closed ? " on " : " to ") + gap + " mm between the jaws";
  }
  return out;
}

std::vector<double> numbers_in(const std::string& text) {
  std::vector<double> out;
  std::string cleaned;
  for (char c : text) cleaned += (c == '[' || c == ']' || c == ',') ? ' ' : c;
  std::istringstream in(cleaned);
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (end != tok.c_str() && *end == '\0') out.push_back(v);
  }
  return out;
}

}  // namespace mortar::robot_program::internal
