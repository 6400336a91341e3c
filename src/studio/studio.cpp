#include "mortar/studio/studio.hpp"

#include <sys/stat.h>

#include <chrono>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>

#include "assets.hpp"
#include "export_view.hpp"
#include "mortar/core/atomic_files.hpp"
#include "mortar/core/json_text.hpp"
#include "mortar/core/utf8.hpp"
#include "mortar/scene/scene_io.hpp"
#include "mortar/session/plan_json.hpp"
#include "mortar/session/session_io.hpp"
#include "mortar/studio/errors.hpp"
#include "mortar/studio/views.hpp"

namespace mortar::studio {

namespace fs = std::filesystem;
using nlohmann::json;

struct Studio::Entry {
  Entry(std::string id_, session::Session s) : id(std::move(id_)), session(std::move(s)) {}
  Entry(std::string id_, nlohmann::json summary_) : id(std::move(id_)), summary(std::move(summary_)) {}
  std::mutex mutex;  // guards everything below
  std::string id;
  // A saved session is resumed (its turns replayed) when it is first used, so the studio listens
  // at once however long its saved plans are; until then the list shows `summary`.
  std::optional<session::Session> session;
  nlohmann::json summary;
  std::string updated;  // ISO 8601, UTC
};

namespace {

// A failure on the way through a handler: becomes the error response.
struct ApiFailure {
  ApiErrorKind kind;
  std::string message;
};

Response json_response(int status, const json& body) {
  Response r;
  r.status = status;
  // Text is checked where it enters; should any invalid byte slip through, it is shown as U+FFFD
  // instead of failing the answer.
  r.body = body.dump(-1, ' ', false, json::error_handler_t::replace);
  return r;
}

Response error_response(ApiErrorKind kind, const std::string& message) {
  Response r;
  r.status = http_error(kind).status;
  r.body = error_body(kind, message);
  return r;
}

std::string iso_time(std::time_t t) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string now_iso() { return iso_time(std::time(nullptr)); }

// "s-20261101-120304-3f2a9c": sortable by creation, unguessable enough for one person's studio.
std::string new_id() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  static std::mutex m;
  static std::mt19937_64 rng{std::random_device{}()};
  std::lock_guard lock(m);
  char tail[16];
  std::snprintf(tail, sizeof tail, "%06llx", static_cast<unsigned long long>(rng() & 0xffffff));
  return std::string("s-") + stamp + "-" + tail;
}

bool valid_id(const std::string& id) {
  if (id.empty() || id.size() > 64) return false;
  for (char c : id) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) return false;
  }
  return true;
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t i = 0;
  while (i < path.size()) {
    while (i < path.size() && path[i] == '/') ++i;
    if (i >= path.size()) break;
    const std::size_t j = path.find('/', i);
    parts.push_back(path.substr(i, j == std::string::npos ? std::string::npos : j - i));
    if (j == std::string::npos) break;
    i = j;
  }
  return parts;
}

// The body as a JSON object; an empty body is an empty object. Whatever JSON readers disagree
// on (a repeated key, a BOM, a NUL byte, a number too large) is refused with its place.
json parse_object(const std::string& body) {
  if (body.find_first_not_of(" \t\r\n") == std::string::npos) return json::object();
  Diagnostics diag;
  auto j = parse_json_text(body, diag);
  if (!j) {
    throw ApiFailure{ApiErrorKind::kMalformedJson, "The request body " + diag.joined() +
                                                       ". Send a JSON object, e.g. {\"text\": \"…\"}."};
  }
  if (!j->is_object()) {
    throw ApiFailure{ApiErrorKind::kInvalidRequest, "The request body must be a JSON object, e.g. {\"text\": \"…\"}."};
  }
  return std::move(*j);
}

std::string title_of(const session::Session& s) {
  for (const auto& t : s.turns()) {
    if (!t.said.empty()) return utf8_shorten(t.said, 80);  // never cut inside a character
  }
  return "New session";
}

// What the list shows of a saved session before it is resumed, read from its file: the turns and
// the approval as saved; placements and motions are null (known once it is resumed). Whatever a
// JSON reader could take two ways (core/json_text.hpp) is refused here, with its place.
std::optional<json> saved_summary(const std::string& path, Diagnostics& diag) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) {
    diag.add("file", "cannot be read");
    return std::nullopt;
  }
  auto j = parse_json_text(text.str(), diag);
  if (!j) return std::nullopt;
  if (!j->is_object() || j->value("format", "") != session::kSessionFormat || !j->contains("turns") ||
      !(*j)["turns"].is_array() || !j->contains("scene") || !(*j)["scene"].is_object()) {
    diag.add("file", "is not a mortar session file (format, scene and turns)");
    return std::nullopt;
  }
  std::string title = "New session";
  for (const auto& t : (*j)["turns"]) {
    if (t.is_object() && t.contains("said") && t["said"].is_string() && !t["said"].get<std::string>().empty()) {
      title = utf8_shorten(repair_utf8(t["said"].get<std::string>()), 80);
      break;
    }
  }
  const json& scene = (*j)["scene"];
  return json{{"id", std::filesystem::path(path).stem().string()},
              {"title", title},
              {"scene", scene.contains("name") && scene["name"].is_string() ? repair_utf8(scene["name"].get<std::string>()) : ""},
              {"turns", (*j)["turns"].size()},
              {"placements", nullptr},
              {"motions", nullptr},
              {"approved", j->contains("approved") && (*j)["approved"] == true},
              {"resumed", false}};
}

json summary_of(const std::string& id, const session::Session& s, const std::string& updated) {
  return {{"id", id},
          {"title", title_of(s)},
          {"scene", s.scene().name()},
          {"turns", s.turns().size()},
          {"placements", s.plan().layout.placements.size()},
          {"motions", s.plan().motions.size()},
          {"approved", s.approved()},
          {"resumed", true},
          {"updated", updated}};
}

void require_method(const Request& r, const char* allowed) {
  if (r.method != allowed && !(std::string_view(allowed) == "GET" && r.method == "HEAD")) {
    throw ApiFailure{ApiErrorKind::kMethodNotAllowed, "This address takes " + std::string(allowed) + ", not " +
                                                          r.method + "."};
  }
}

std::string header_of(const Request& r, const char* name) {
  const auto it = r.headers.find(name);
  return it == r.headers.end() ? "" : it->second;
}

// A page file: revalidated by its ETag (304 when the browser has it), and sent compressed as it
// was at build time when the browser takes that encoding.
Response asset_response(const Request& r, const internal::Asset& a) {
  Response res;
  res.content_type = std::string(a.content_type);
  res.headers.emplace_back("Cache-Control", "no-cache");
  res.headers.emplace_back("ETag", std::string(a.etag));
  res.headers.emplace_back("Vary", "Accept-Encoding");
  if (header_of(r, "if-none-match") == a.etag) {
    res.status = 304;
    return res;
  }
  const std::string accepts = header_of(r, "accept-encoding");
  if (!a.brotli.empty() && accepts.find("br") != std::string::npos) {
    res.body = std::string(a.brotli);
    res.headers.emplace_back("Content-Encoding", "br");
  } else if (!a.gzip.empty() && accepts.find("gzip") != std::string::npos) {
    res.body = std::string(a.gzip);
    res.headers.emplace_back("Content-Encoding", "gzip");
  } else {
    res.body = std::string(a.data);
  }
  return res;
}

// The program of an approved plan (export) or what its preflight finds (preflight).
Response export_answer(const Request& r, const session::Session& s, const std::string& session_file, bool download) {
  const auto it = r.query.find("format");
  auto format = internal::export_format(s.scene(), it == r.query.end() ? "" : it->second);
  if (!format) throw ApiFailure{ApiErrorKind::kInvalidRequest, format.error().message()};
  if (!download) return json_response(200, internal::preflight_view(s, *format, session_file));
  if (!s.approved()) {
    throw ApiFailure{ApiErrorKind::kConflict,
                     s.plan().layout.placements.empty()
                         ? "There is no plan to export yet: say what to build, check it, approve it, then export."
                         : "The plan has not been approved, and only an approved plan is exported: check it in "
                           "3D, press Approve plan, then export."};
  }
  auto d = internal::program_download(s, *format, session_file);
  if (!d) throw ApiFailure{ApiErrorKind::kConflict, d.error().message()};
  Response res;
  res.content_type = d->content_type;
  res.body = std::move(d->bytes);
  res.headers.emplace_back("Content-Disposition", "attachment; filename=\"" + d->name + "\"");
  res.headers.emplace_back("Cache-Control", "no-store");
  return res;
}

}  // namespace

Studio::Studio(scene::Scene scene, StudioConfig config) : scene_(std::move(scene)), config_(std::move(config)) {}
Studio::~Studio() = default;

std::size_t Studio::session_count() const {
  std::shared_lock lock(mutex_);
  return sessions_.size();
}

std::shared_ptr<interpret::Interpreter> Studio::interpreter() const {
  return config_.make_interpreter ? config_.make_interpreter() : nullptr;
}

std::string Studio::path_of(const std::string& id) const {
  return (fs::path(config_.sessions_dir) / (id + ".json")).string();
}

Expected<std::vector<std::string>> Studio::open() {
  std::vector<std::string> problems;
  std::error_code ec;
  fs::create_directories(config_.sessions_dir, ec);
  if (ec || !fs::is_directory(config_.sessions_dir)) {
    return Error(ErrorCode::kUnavailable, "Cannot use '" + config_.sessions_dir +
                                              "' as the sessions directory: " +
                                              (ec ? ec.message() : "it is not a directory") +
                                              ". Give another with --sessions DIR.");
  }
  // Temporaries of saves that a killed process never finished.
  if (const std::size_t stale = remove_stale_temporaries(config_.sessions_dir); stale > 0) {
    problems.push_back(config_.sessions_dir + ": removed " + std::to_string(stale) + " temporary file" +
                       (stale == 1 ? "" : "s") + " left by a save that was cut off");
  }
  std::map<std::string, std::shared_ptr<Entry>> loaded;
  for (const auto& e : fs::directory_iterator(config_.sessions_dir, ec)) {
    const fs::path& p = e.path();
    if (p.extension() != ".json" || p.filename().string().front() == '.') continue;
    const std::string id = p.stem().string();
    if (!valid_id(id)) continue;
    // Only read here (what the list shows); the turns are replayed when the session is first used.
    Diagnostics diag;
    auto summary = saved_summary(p.string(), diag);
    if (!summary) {
      problems.push_back(p.string() + ": not resumed (the file is kept as it is): " + diag.joined());
      continue;
    }
    auto entry = std::make_shared<Entry>(id, std::move(*summary));
    struct stat st {};
    entry->updated = ::stat(p.c_str(), &st) == 0 ? iso_time(st.st_mtime) : now_iso();
    loaded.emplace(id, std::move(entry));
  }
  if (ec) problems.push_back(config_.sessions_dir + ": could not list every file: " + ec.message());
  std::unique_lock lock(mutex_);
  for (auto& [id, entry] : loaded) sessions_.emplace(id, std::move(entry));
  return problems;
}

session::Session& Studio::resume(Entry& e) const {
  if (e.session) return *e.session;
  Diagnostics diag;
  const auto started = std::chrono::steady_clock::now();
  auto s = session::load_session_file(path_of(e.id), diag, interpreter());
  if (!s) {
    throw ApiFailure{ApiErrorKind::kUnavailable, "The session '" + e.id + "' could not be resumed from " + path_of(e.id) +
                                                     " (the file is kept as it is): " + diag.joined()};
  }
  e.session.emplace(std::move(*s));
  e.session->set_motion(config_.motion);
  if (config_.progress) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    char took[32];
    std::snprintf(took, sizeof took, "%.1f s", seconds);
    const auto count = [](std::size_t n, const char* what) {
      return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
    };
    config_.progress("resumed session " + e.id + " (" + count(e.session->turns().size(), "turn") + ", " +
                     count(e.session->plan().layout.placements.size(), "placement") + ") in " + took);
  }
  return *e.session;
}

std::shared_ptr<Studio::Entry> Studio::find(const std::string& id) const {
  std::shared_lock lock(mutex_);
  const auto it = sessions_.find(id);
  if (it == sessions_.end()) {
    throw ApiFailure{ApiErrorKind::kNotFound, "There is no session '" + id +
                                                  "'. GET /api/sessions lists them; POST /api/sessions starts one."};
  }
  return it->second;
}

Response Studio::handle(const Request& raw) noexcept {
  try {
    // The path is text from outside: made valid UTF-8 once, here (messages quote it).
    Request request{raw.method, repair_utf8(raw.path), raw.body, {}, raw.headers};
    for (const auto& [k, v] : raw.query) request.query.emplace(repair_utf8(k), repair_utf8(v));
    if (request.body.size() > config_.max_body_bytes) {
      return error_response(ApiErrorKind::kPayloadTooLarge,
                            "The request body is " + std::to_string(request.body.size()) + " bytes; at most " +
                                std::to_string(config_.max_body_bytes) + " are accepted.");
    }
    return route(request);
  } catch (const ApiFailure& f) {
    return error_response(f.kind, f.message);
  } catch (const std::exception& e) {
    return error_response(ApiErrorKind::kInternal,
                          std::string("Something went wrong inside mortar (please report it): ") + e.what());
  } catch (...) {
    return error_response(ApiErrorKind::kInternal, "Something went wrong inside mortar (please report it).");
  }
}

Response Studio::route(const Request& r) {
  const std::vector<std::string> parts = split_path(r.path);
  // The page.
  if (parts.empty() || parts[0] != "api") {
    const internal::Asset* a = internal::find_asset(r.path);
    if (!a) throw ApiFailure{ApiErrorKind::kNotFound, "There is no page at '" + r.path + "'. The studio is at /."};
    require_method(r, "GET");
    return asset_response(r, *a);
  }
  const std::size_t n = parts.size();
  if (n == 2 && parts[1] == "health") {
    require_method(r, "GET");
    return json_response(200, {{"ok", true}, {"sessions", session_count()}, {"page_built", internal::assets_built()}});
  }
  if (n == 2 && parts[1] == "scene") {
    require_method(r, "GET");
    return json_response(200, scene::scene_to_json(scene_));
  }
  if (n == 2 && parts[1] == "robot") {
    require_method(r, "GET");
    return json_response(200, robot_view(scene_));
  }
  if (n == 2 && parts[1] == "sessions") {
    if (r.method == "GET" || r.method == "HEAD") {
      std::vector<std::shared_ptr<Entry>> all;
      {
        std::shared_lock lock(mutex_);
        for (const auto& [id, e] : sessions_) all.push_back(e);
      }
      std::vector<json> list;
      for (const auto& e : all) {
        std::lock_guard lock(e->mutex);
        list.push_back(e->session ? summary_of(e->id, *e->session, e->updated) : e->summary);
        list.back()["updated"] = e->updated;
      }
      std::sort(list.begin(), list.end(), [](const json& a, const json& b) {
        return a["updated"] != b["updated"] ? a["updated"] > b["updated"] : a["id"] > b["id"];
      });
      return json_response(200, {{"sessions", list}});
    }
    require_method(r, "POST");
    (void)parse_object(r.body);
    auto entry = std::make_shared<Entry>(new_id(), session::Session(scene_, interpreter()));
    entry->session->set_motion(config_.motion);
    entry->updated = now_iso();
    std::lock_guard elock(entry->mutex);
    if (auto ok = session::save_session_file(path_of(entry->id), *entry->session); !ok) {
      throw ApiFailure{ApiErrorKind::kUnavailable, ok.error().message()};
    }
    {
      std::unique_lock lock(mutex_);
      if (!sessions_.emplace(entry->id, entry).second) {
        throw ApiFailure{ApiErrorKind::kConflict, "Two sessions were started in the same instant; please try again."};
      }
    }
    return json_response(201, {{"id", entry->id}, {"session", session_view(*entry->session)}, {"saved", true}});
  }
  if (n >= 3 && parts[1] == "sessions") {
    const std::string& id = parts[2];
    if (!valid_id(id)) {
      throw ApiFailure{ApiErrorKind::kNotFound, "There is no session '" + id + "': session ids are letters, digits, - and _."};
    }
    const std::string what = n == 3 ? "" : parts[3];
    if (n > 4 || (n == 4 && what != "plan" && what != "robot" && what != "meshes" && what != "file" && what != "say" && what != "undo" &&
                  what != "approve" && what != "preflight" && what != "export")) {
      throw ApiFailure{ApiErrorKind::kNotFound, "There is no endpoint '" + r.path + "'."};
    }
    // Check the method before touching the session, so a wrong method is 405 even for a
    // session that is busy.
    const bool change = what == "say" || what == "undo" || what == "approve";
    require_method(r, change ? "POST" : "GET");
    std::string text;
    if (what == "say") {
      const json body = parse_object(r.body);
      const auto it = body.find("text");
      if (it == body.end() || !it->is_string()) {
        throw ApiFailure{ApiErrorKind::kInvalidRequest, "Say needs {\"text\": \"…\"}: the instruction as a string."};
      }
      text = it->get<std::string>();
      const auto b = text.find_first_not_of(" \t\r\n");
      text = b == std::string::npos ? "" : text.substr(b, text.find_last_not_of(" \t\r\n") - b + 1);
      if (text.empty()) throw ApiFailure{ApiErrorKind::kInvalidRequest, "The instruction is empty: say what to build or change."};
      if (text.size() > config_.max_text_chars) {
        throw ApiFailure{ApiErrorKind::kInvalidRequest, "The instruction is " + std::to_string(text.size()) +
                                                            " characters long; at most " +
                                                            std::to_string(config_.max_text_chars) + " are accepted."};
      }
    } else if (change) {
      (void)parse_object(r.body);
    }
    const std::shared_ptr<Entry> e = find(id);
    std::lock_guard lock(e->mutex);
    session::Session& s = resume(*e);
    if (what.empty()) return json_response(200, {{"id", id}, {"session", session_view(s)}});
    if (what == "plan") return json_response(200, plan_view(s));
    if (what == "meshes") return json_response(200, meshes_view(s.scene()));
    if (what == "robot") {
      json j = robot_view(s.scene());
      j["export_formats"] = json::array();
      for (const auto f : internal::export_formats(s.scene())) j["export_formats"].push_back(robot_program::to_string(f));
      return json_response(200, j);
    }
    if (what == "preflight" || what == "export") return export_answer(r, s, path_of(id), what == "export");
    if (what == "file") return json_response(200, session::session_to_json(s));
    json out;
    if (what == "approve") {
      if (auto ok = s.approve(); !ok) throw ApiFailure{ApiErrorKind::kConflict, ok.error().message()};
    } else {
      const session::Turn& t =
          what == "say" ? s.say(text) : s.apply(json::array({{{"op", "UNDO"}}}), "undo", "studio");
      // The turn as the conversation shows it; its plan is the session's, sent once (a 1,000-brick
      // plan's motions twice would be another 1.4 MB).
      out["turn"] = turn_view(t, s.scene());
    }
    e->updated = now_iso();
    // The change is made; if the disk refuses it, say so but keep the session in memory.
    if (auto ok = session::save_session_file(path_of(id), s); !ok) {
      out["saved"] = false;
      out["warning"] = ok.error().message();
    } else {
      out["saved"] = true;
    }
    out["id"] = id;
    out["session"] = session_view(s);
    return json_response(200, out);
  }
  throw ApiFailure{ApiErrorKind::kNotFound, "There is no endpoint '" + r.path + "'."};
}

}  // namespace mortar::studio
