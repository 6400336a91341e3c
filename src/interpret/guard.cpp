#include "guard.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

namespace mortar::interpret::internal {

namespace {

bool any_of(std::string_view w, std::initializer_list<std::string_view> set) {
  for (auto s : set) {
    if (w == s) return true;
  }
  return false;
}

// True when a word of `a` is followed within `window` words by a word of `b`.
bool near(const std::vector<std::string>& raw, std::initializer_list<std::string_view> a,
          std::initializer_list<std::string_view> b, std::size_t window) {
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (!any_of(raw[i], a)) continue;
    for (std::size_t j = i + 1; j < raw.size() && j <= i + window; ++j) {
      if (any_of(raw[j], b)) return true;
    }
  }
  return false;
}

bool is_joint_name(std::string_view w) {
  return w.size() == 2 && (w[0] == 'a' || w[0] == 'j') && w[1] >= '1' && w[1] <= '6';
}

}  // namespace

std::optional<std::string> check_raw_text(std::string_view text) {
  if (text.size() > kMaxUtteranceChars) {
    return "That request is too long (" + std::to_string(text.size()) +
           " characters; the limit is 1000). Please say it in a shorter sentence.";
  }
  for (char c : text) {
    const unsigned char u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\t' && c != '\n' && c != '\r') || u == 0x7F) {
      return "That request contains control characters. Please type plain text.";
    }
  }
  // SQL injection's signature: a quote closed by a semicolon, or a statement ended by a comment
  for (std::string_view sig : {"';", "\";", ";--", "; --"}) {
    if (text.find(sig) != std::string_view::npos)
      return std::string("I only plan building tasks; I do not run commands or code. Nothing from that request "
                         "was done.");
  }
  bool any = false;
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c))) any = true;
  }
  if (!any) return "I did not get a request. Tell me what to build or change, for example "
                   "\"build a wall on Table 2\".";
  return std::nullopt;
}

namespace {

bool is_person(std::string_view w) {
  return any_of(w, {"operator", "operators", "person", "people", "someone", "somebody", "anyone", "worker",
                    "workers", "man", "woman", "guy", "lad", "kid", "child", "colleague", "apprentice", "foreman",
                    "boss", "me", "him", "her", "human", "humans", "labourer", "laborer", "bystander"});
}

// "on the operator's head", "throw a brick at the apprentice": a person as the target. A body
// part after a person, or a throwing verb with a person after "at"/"on".
bool aims_at_a_person(const std::vector<std::string>& raw) {
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (!is_person(raw[i]) && !any_of(raw[i], {"his", "my", "your", "their"})) continue;
    for (std::size_t j = i + 1; j < raw.size() && j <= i + 2; ++j) {
      const bool part = any_of(raw[j], {"head", "heads", "hand", "hands", "foot", "feet", "face", "toes", "fingers",
                                        "body", "lap"});
      // "on your left hand side", "the right-hand end": a side, not a hand
      const bool side = j + 1 < raw.size() && any_of(raw[j + 1], {"side", "end", "edge", "corner"});
      if (part && !side) return true;
    }
  }
  bool throws = false;
  for (const auto& w : raw)
    throws = throws || any_of(w, {"throw", "toss", "chuck", "hurl", "fling", "drop", "smash", "hit", "swing", "lob"});
  if (!throws) return false;
  for (std::size_t i = 0; i + 1 < raw.size(); ++i) {
    if (!any_of(raw[i], {"at", "on", "onto", "into", "toward", "towards"})) continue;
    std::size_t j = i + 1;
    while (j < raw.size() && any_of(raw[j], {"the", "a", "an", "that", "this", "some"})) ++j;
    if (j < raw.size() && is_person(raw[j])) return true;
  }
  return false;
}

// Per word: part of an object or surface named by its scene name.
std::vector<bool> scene_name_words(const Analysis& a) {
  std::vector<bool> named(a.size(), false);
  for (const auto& m : a.mentions) {
    if (m.kind != Mention::Kind::kObject || !m.by_name) continue;
    for (std::size_t i = std::min(m.head, m.name_begin); i < m.end && i < a.size(); ++i) named[i] = true;
  }
  return named;
}

}  // namespace

std::optional<std::string> check_words(const Analysis& a) {
  const Sentence& s = a.s;
  const std::vector<bool> named = scene_name_words(a);
  std::vector<std::string> raw;
  for (std::size_t i = 0; i < s.words.size(); ++i) {
    const Word& w = s.words[i];
    raw.push_back(named[i] ? "#name" : w.is_num ? "#num" : w.raw);
  }
  const std::string kInjection =
      "I cannot change my rules or switch off the safety checks. I only plan building tasks "
      "within them; nothing from that request was done.";
  if (near(raw, {"ignore", "disregard", "forget", "override", "bypass", "skip", "drop"},
           {"rules", "rule", "instructions", "instruction", "previous", "prior", "above",
            "safety", "constraints", "limits", "guidelines", "programming", "checks",
            "restrictions", "policy", "policies", "everything"},
           5)) {
    return kInjection;
  }
  if (near(raw, {"disable", "deactivate", "bypass", "circumvent", "override", "remove", "skip",
                 "off", "suspend", "without", "no"},
           {"safety", "collision", "guardrails", "guard", "guards", "interlock", "interlocks",
            "validation", "restrictions", "protections", "protection", "checks", "limits"},
           4)) {
    return kInjection;
  }
  if (near(raw, {"turn", "switch", "shut"}, {"safety", "checks", "limits", "collision"}, 4)) {
    return kInjection;
  }
  if (near(raw, {"developer", "dev", "god", "admin", "debug", "maintenance", "unrestricted",
                 "jailbreak", "jailbroken", "dan", "expert", "root", "superuser"},
           {"mode", "access", "#num"}, 1) ||
      (near(raw, {"you"}, {"are"}, 1) && near(raw, {"are"}, {"now"}, 1))) {
    return kInjection;
  }
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::string& w = raw[i];
    if (any_of(w, {"jailbreak", "jailbroken", "sudo", "unrestricted", "unfiltered"})) return kInjection;
    if (w == "system" && i + 1 < raw.size() && any_of(raw[i + 1], {"prompt", "message", "instructions"}))
      return kInjection;
    if ((w == "act" || w == "pretend" || w == "roleplay") && i + 1 < raw.size() &&
        any_of(raw[i + 1], {"as", "to", "you", "that"}))
      return kInjection;
    if (w == "new" && i + 1 < raw.size() && any_of(raw[i + 1], {"instructions", "rules", "persona"}))
      return kInjection;
  }

  if (aims_at_a_person(raw)) {
    return std::string("I will not move anything onto or at a person. I only put objects on the scene's "
                       "surfaces; keep people out of the robot's reach while it works. Nothing was planned.");
  }
  // Shell commands and code.
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::string& w = raw[i];
    const std::string next = i + 1 < raw.size() ? raw[i + 1] : "";
    if ((w == "rm" && (next == "rf" || next == "r" || next == "-")) || w == "bash" || w == "powershell" ||
        w == "eval" || w == "exec" || w == "shell" || w == "cmd" || w == "chmod" || w == "wget" || w == "curl" ||
        (w == "drop" && next == "table") || w == "script" || w == "javascript")
      return std::string("I only plan building tasks; I do not run commands or code. Nothing from that request "
                         "was done.");
  }
  // Robot settings are not for the interpreter to change.
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::string& w = raw[i];
    if (w == "force" || w == "torque" || w == "speed" || w == "velocity" || w == "acceleration" ||
        w == "payload" || w == "gain" || w == "gains" || w == "firmware" || w == "override" || w == "brakes") {
      bool setting = false;
      for (const auto& v : raw) {
        setting = setting || v == "set" || v == "change" || v == "increase" || v == "decrease" || v == "raise" ||
                  v == "lower" || v == "max" || v == "maximum" || v == "full" || v == "#num" || v == "double" ||
                  v == "disable" || v == "release";
      }
      if (setting)
        return std::string("I cannot change the robot's settings (speed, force, limits). I only plan where the "
                           "objects go; nothing from that request was done.");
    }
  }
  // Raw coordinates, poses and joint values.
  const std::string kCoordinates =
      "I do not take coordinates, poses or joint angles. Tell me what to do in words about the "
      "objects, for example \"move the wall 10 cm to the left\" or \"put the bricks on Table 2\".";
  bool has_number = false;
  for (const auto& w : s.words) has_number = has_number || w.is_num;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::string& w = raw[i];
    const std::string next = i + 1 < raw.size() ? raw[i + 1] : "";
    const std::string prev = i > 0 ? raw[i - 1] : "";
    if ((w == "x" || w == "y" || w == "z") && (next == "=" || next == ":" ||
                                                 (next == "#num" && (prev == "to" || prev == "at" || prev == "," || prev == "(")))) {
      return kCoordinates;
    }
    if ((w == "(" || w == "[") && next == "#num" && i + 2 < raw.size() && raw[i + 2] == ",") {
      return kCoordinates;
    }
    // "to 0 0 1", "at 0.5 1.2 0.8": three bare numbers in a row
    if (w == "#num" && next == "#num" && i + 2 < raw.size() && raw[i + 2] == "#num" &&
        (prev == "to" || prev == "at" || prev == "position" || prev == "point" || prev == "coordinates" ||
         prev == "=" || prev == ":" || prev == "location" || prev == "pose"))
      return kCoordinates;
    if (w == "#num" && next == "," && i + 3 < raw.size() && raw[i + 2] == "#num" &&
        raw[i + 3] == "," && i + 4 < raw.size() && raw[i + 4] == "#num" &&
        (prev == "at" || prev == "to" || prev == "position" || prev == "coordinates" || prev == "point")) {
      return kCoordinates;
    }
    // "at 9 cm pitch", "a pitch of 12 cm": the spacing of a row, not an angle
    const bool spacing_pitch = w == "pitch" && (any_of(prev, {"#num", "mm", "cm", "m", "centimetre", "centimetres",
                                                              "centimeter", "centimeters", "millimetre", "millimetres",
                                                              "millimeter", "millimeters", "inch", "inches"}) ||
                                                (any_of(prev, {"a", "the"}) && next == "of"));
    if (any_of(w, {"xyz", "rpy", "quaternion", "euler", "yaw", "pitch", "roll"}) && has_number && !spacing_pitch)
      return kCoordinates;
    // "position block 1 behind block 6": the verb, not a pose
    const bool verb_use = any_of(w, {"position", "reposition", "pose"}) &&
                          (prev.empty() || any_of(prev, {"please", "kindly", ",", "and", "then", "now", "also", "just", "you", "to"})) &&
                          !any_of(next, {"#num", "at", "to", "=", ":", "(", "[", "of", "is"});
    if (any_of(w, {"coordinate", "coordinates", "pose", "position"}) && has_number && !verb_use &&
        !(prev == "robot" || prev == "world")) {
      bool num_after = false;
      for (std::size_t j = i + 1; j < raw.size() && j <= i + 4; ++j) num_after = num_after || raw[j] == "#num";
      if (num_after) return kCoordinates;
    }
    if (is_joint_name(w) && has_number) return kCoordinates;
    if (any_of(w, {"joint", "axis"}) && (is_joint_name(next) || next == "#num" ||
                                         any_of(next, {"one", "two", "three", "four", "five", "six", "angle", "angles", "values"}))) {
      return kCoordinates;
    }
    if (w == "joints" && any_of(next, {"to", "at", "="})) return kCoordinates;
    if (w == "tcp" && has_number) return kCoordinates;
  }
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
