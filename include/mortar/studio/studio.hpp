#pragma once
// The studio's JSON API, independent of the HTTP library: a request in, a response out, never
// an exception. Sessions live in memory, each behind its own lock, and on disk as session files
// (one per session, rewritten atomically after every change), so a restart resumes them all.
//
//   GET  /api/health                    {"ok": true, "sessions": n}
//   GET  /api/scene                     the studio's scene (CONTRACT §3)
//   GET  /api/robot                     the robot geometry for that scene
//   GET  /api/sessions                  {"sessions": [{id, title, scene, turns, placements, motions, approved,
//                                        resumed, updated}]} (placements and motions null until resumed)
//   POST /api/sessions                  a new session on the studio's scene → 201 {"id", "session"}
//   GET  /api/sessions/ID               {"id", "session": {scene, turns, plan, approved, undo_depth}}
//   GET  /api/sessions/ID/plan          the current plan (placements, motions, …)
//   GET  /api/sessions/ID/robot         the robot geometry for the session's scene
//   GET  /api/sessions/ID/meshes        the triangles of the scene's objects that name a mesh (meshes_view)
//   GET  /api/sessions/ID/file          the session file (for `mortar export --session`)
//   POST /api/sessions/ID/say           {"text": "…"} → {"turn", "session", "saved"}: the turn as the
//                                        conversation shows it (turn_view); the plan is session.plan
//   POST /api/sessions/ID/undo          the "undo" turn → same shape as say
//   POST /api/sessions/ID/approve       → {"session", "saved"}; 409 when there is no plan
//   GET  /api/sessions/ID/preflight?format=F  what the export's preflight finds, and the download's name
//   GET  /api/sessions/ID/export?format=F     the program: its one file, or its files in a ZIP;
//                                             409 while the plan is not approved
//   GET  /, /studio.js, /studio.css     the page (built into the binary)
// Errors: see errors.hpp.
#include <functional>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mortar/execute/trajectory.hpp"
#include "mortar/interpret/interpreter.hpp"
#include "mortar/scene/scene.hpp"
#include "mortar/session/session.hpp"

namespace mortar::studio {

struct Request {
  std::string method;  // GET, POST, …
  std::string path;    // without the query string
  std::string body;
  std::map<std::string, std::string> query;  // the query string's parameters, decoded
  // The request headers the API reads, by lower-case name: accept-encoding, if-none-match.
  std::map<std::string, std::string> headers;
};

struct Response {
  int status = 200;
  std::string content_type = "application/json; charset=utf-8";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;
};

struct StudioConfig {
  std::string sessions_dir = "sessions";
  std::size_t max_body_bytes = 64 * 1024;  // [bytes] larger request bodies are refused (413)
  std::size_t max_text_chars = 2000;       // an instruction longer than this is refused (400)
  // A fresh interpreter for each session; null means the built-in one.
  std::function<std::shared_ptr<interpret::Interpreter>()> make_interpreter;
  // Told one plain line whenever something slow happens (a saved session resumed); may be null.
  std::function<void(const std::string&)> progress;
  // How every session's plans are timed (--speed); a resumed session times its later turns so.
  execute::Settings motion;
};

class Studio {
 public:
  Studio(scene::Scene scene, StudioConfig config);
  ~Studio();
  Studio(const Studio&) = delete;
  Studio& operator=(const Studio&) = delete;

  // Creates the sessions directory if needed and lists every session file in it. A file that
  // cannot be read stays on disk untouched and is reported, one plain line per file. A session's
  // turns are replayed when it is first used (resume()), so the studio answers at once however
  // many long sessions are saved.
  Expected<std::vector<std::string>> open();

  // Answers one request; safe to call from many threads at once.
  Response handle(const Request& request) noexcept;

  const StudioConfig& config() const { return config_; }
  std::size_t session_count() const;

 private:
  struct Entry;
  Response route(const Request& request);
  std::shared_ptr<Entry> find(const std::string& id) const;
  // The entry's session, resumed from its file on first use (the entry's lock held).
  session::Session& resume(Entry& entry) const;
  std::shared_ptr<interpret::Interpreter> interpreter() const;
  std::string path_of(const std::string& id) const;

  scene::Scene scene_;
  StudioConfig config_;
  mutable std::shared_mutex mutex_;  // guards sessions_ (the map, not the sessions)
  std::map<std::string, std::shared_ptr<Entry>> sessions_;
};

}  // namespace mortar::studio
