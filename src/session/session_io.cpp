#include "mortar/session/session_io.hpp"

#include "mortar/core/json_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mortar/scene/scene_io.hpp"

namespace mortar::session {

using nlohmann::json;

namespace {

std::optional<Status> status_from_string(const std::string& s) {
  for (Status st : {Status::kOk, Status::kNeedsClarification, Status::kInfeasible, Status::kRejected}) {
    if (to_string(st) == s) return st;
  }
  return std::nullopt;
}

json turn_record(const Turn& t) {
  json out = {{"turn", t.number},       {"said", t.said},
              {"status", to_string(t.status)}, {"message", t.message},
              {"primitives", t.primitives}, {"backend", t.backend}};
  if (!t.choices.empty()) out["choices"] = t.choices;
  if (!t.subject.empty()) out["subject"] = t.subject;
  if (t.answer) out["answer"] = true;
  return out;
}

// Reads one turn record; problems go to `diag` under `path`.
std::optional<Turn> parse_turn(const json& j, const std::string& path, Diagnostics& diag) {
  if (!j.is_object()) {
    diag.add(path, "must be an object with said, status, message and primitives");
    return std::nullopt;
  }
  const std::size_t before = diag.size();
  Turn t;
  auto text = [&](const char* key, std::string& out, bool required) {
    const auto it = j.find(key);
    if (it == j.end()) {
      if (required) diag.add(path + "." + key, "is missing (a string is expected)");
      return;
    }
    if (!it->is_string()) {
      diag.add(path + "." + key, "must be a string");
      return;
    }
    out = it->get<std::string>();
  };
  text("said", t.said, true);
  text("message", t.message, true);
  text("backend", t.backend, false);
  text("subject", t.subject, false);
  std::string status;
  text("status", status, true);
  if (const auto st = status_from_string(status)) {
    t.status = *st;
  } else if (j.contains("status") && j["status"].is_string()) {
    diag.add(path + ".status", "is \"" + status + "\"; expected ok, needs_clarification, infeasible or rejected");
  }
  if (const auto it = j.find("primitives"); it != j.end()) {
    if (!it->is_array()) {
      diag.add(path + ".primitives", "must be an array of primitives");
    } else {
      t.primitives = *it;
    }
  } else if (t.status == Status::kOk) {
    diag.add(path + ".primitives", "is missing: an accepted turn must record the program it applied");
  }
  if (const auto it = j.find("answer"); it != j.end()) {
    if (!it->is_boolean()) diag.add(path + ".answer", "must be true or false");
    else t.answer = it->get<bool>();
  }
  if (const auto it = j.find("choices"); it != j.end()) {
    if (!it->is_array()) {
      diag.add(path + ".choices", "must be an array of strings");
    } else {
      for (std::size_t i = 0; i < it->size(); ++i) {
        if (!(*it)[i].is_string()) {
          diag.add(path + ".choices[" + std::to_string(i) + "]", "must be a string");
        } else {
          t.choices.push_back((*it)[i].get<std::string>());
        }
      }
    }
  }
  if (diag.size() != before) return std::nullopt;
  return t;
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

json session_to_json(const Session& session) {
  json turns = json::array();
  for (const Turn& t : session.turns()) turns.push_back(turn_record(t));
  return {{"format", kSessionFormat},
          {"version", kSessionVersion},
          {"scene", scene::scene_to_json(session.scene())},
          {"turns", std::move(turns)},
          {"approved", session.approved()}};
}

Expected<Session> session_from_json(const json& j, Diagnostics& diag,
                                    std::shared_ptr<interpret::Interpreter> interpreter) {
  const auto fail = [&] { return Error(ErrorCode::kBadInput, "the session was not loaded: " + diag.joined()); };
  if (!j.is_object()) {
    diag.add("", "must be a JSON object (a mortar session)");
    return fail();
  }
  if (!j.contains("format") || j["format"] != kSessionFormat) {
    diag.add("format", "must be \"" + std::string(kSessionFormat) + "\" (is this a session file?)");
  }
  if (!j.contains("version") || !j["version"].is_number_integer()) {
    diag.add("version", "is missing (an integer is expected)");
  } else if (j["version"].get<int>() != kSessionVersion) {
    diag.add("version", "is " + j["version"].dump() + "; this mortar reads version " +
                            std::to_string(kSessionVersion));
  }
  std::optional<scene::Scene> scene;
  if (!j.contains("scene")) {
    diag.add("scene", "is missing (the scene is embedded in the session)");
  } else {
    Diagnostics sd;
    scene = scene::parse_scene(j["scene"], sd);
    for (const auto& d : sd.items()) diag.add(d.path.empty() ? "scene" : "scene." + d.path, d.message);
  }
  std::vector<Turn> turns;
  if (const auto it = j.find("turns"); it == j.end() || !it->is_array()) {
    diag.add("turns", "must be an array of turns");
  } else {
    for (std::size_t i = 0; i < it->size(); ++i) {
      if (auto t = parse_turn((*it)[i], "turns[" + std::to_string(i) + "]", diag)) turns.push_back(std::move(*t));
    }
  }
  bool approved = false;
  if (const auto it = j.find("approved"); it != j.end()) {
    if (!it->is_boolean()) {
      diag.add("approved", "must be true or false");
    } else {
      approved = it->get<bool>();
    }
  }
  if (!diag.empty() || !scene) return fail();

  Session s(std::move(*scene), std::move(interpreter));
  for (std::size_t i = 0; i < turns.size(); ++i) {
    Turn& t = turns[i];
    const std::string path = "turns[" + std::to_string(i) + "]";
    if (t.status != Status::kOk || t.answer) {  // refusals, questions and answers change nothing
      (void)s.restore_turn(std::move(t));
      continue;
    }
    const Turn& again = s.apply(t.primitives, t.said, t.backend);
    if (again.status != Status::kOk) {
      diag.add(path, "was accepted when it was said, but replaying its primitives now gives " +
                         to_string(again.status) + ": " + again.message);
      return fail();
    }
  }
  if (approved) {
    if (auto ok = s.approve(); !ok) {
      diag.add("approved", "is true, but " + ok.error().message());
      return fail();
    }
  }
  return s;
}

mortar::Status save_session_file(const std::string& path, const Session& session) {
  namespace fs = std::filesystem;
  static std::atomic<unsigned> counter{0};
  const std::string text = session_to_json(session).dump(2) + "\n";
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string tmp = (dir / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
                                  std::to_string(counter.fetch_add(1))))
                              .string();
  const auto error = [&](const std::string& what) {
    return Error(ErrorCode::kUnavailable, "Could not save the session to '" + path + "': " + what + ".");
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return error("cannot create '" + tmp + "' (" + errno_text() + ")");
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = errno_text();
      ::close(fd);
      ::unlink(tmp.c_str());
      return error("writing failed (" + why + ")");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const std::string why = errno_text();
    ::close(fd);
    ::unlink(tmp.c_str());
    return error("flushing to disk failed (" + why + ")");
  }
  if (::close(fd) != 0) {
    const std::string why = errno_text();
    ::unlink(tmp.c_str());
    return error("closing failed (" + why + ")");
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = errno_text();
    ::unlink(tmp.c_str());
    return error("renaming the temporary file failed (" + why + ")");
  }
  // The rename itself is durable only once the directory is flushed.
  if (const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
  return Ok{};
}

Expected<Session> load_session_file(const std::string& path, Diagnostics& diag,
                                    std::shared_ptr<interpret::Interpreter> interpreter) {
  const auto j = read_json_file(path, diag);
  if (!j) return Error(ErrorCode::kBadInput, diag.joined(path));
  auto s = session_from_json(*j, diag, std::move(interpreter));
  if (!s) return Error(ErrorCode::kBadInput, diag.joined(path));
  return s;
}

}  // namespace mortar::session
