#include "mortar/core/json_text.hpp"

#include <set>
#include <vector>

#include "mortar/core/utf8.hpp"

namespace mortar {

namespace {

using nlohmann::json;

// Builds the document like nlohmann's own DOM parser, and also remembers where it is (for a
// repeated key) and how deep, and keeps the first error with its byte position.
class Reader final : public nlohmann::json_sax<json> {
 public:
  explicit Reader(Diagnostics& diag) : diag_(diag) {}

  bool null() override { return put(json(nullptr)); }
  bool boolean(bool v) override { return put(json(v)); }
  bool number_integer(number_integer_t v) override { return put(json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return put(json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return put(json(v)); }
  bool string(string_t& v) override { return put(json(std::move(v))); }
  bool binary(binary_t& v) override { return put(json::binary(std::move(v))); }
  bool start_object(std::size_t) override { return open(json::object()); }
  bool start_array(std::size_t) override { return open(json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    Frame& f = frames_.back();
    if (!f.keys.insert(k).second) {
      diag_.add(path(), "gives the key \"" + k +
                            "\" twice; readers disagree on which one counts, so give each key once");
      failed_ = true;
    }
    f.key = k;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) override {
    error_position_ = position;
    error_id_ = e.id;
    error_what_ = e.what();
    return false;
  }

  bool failed() const { return failed_; }
  std::size_t error_position() const { return error_position_; }
  int error_id() const { return error_id_; }
  const std::string& error_what() const { return error_what_; }
  json take() { return std::move(root_); }

 private:
  struct Frame {
    json* value;
    std::string key;             // the key being read, in an object
    std::set<std::string> keys;  // the keys seen so far, in an object
  };

  // Where the next value goes: "objects[2].pose".
  std::string path() const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (i + 1 == frames_.size()) break;
      if (f.value->is_array()) {
        p += "[" + std::to_string(f.value->size() - 1) + "]";
      } else {
        p += (p.empty() ? "" : ".") + f.key;
      }
    }
    return p;
  }

  json* place(json v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    json* parent = frames_.back().value;
    if (parent->is_array()) {
      parent->push_back(std::move(v));
      return &parent->back();
    }
    json& slot = (*parent)[frames_.back().key];
    slot = std::move(v);
    return &slot;
  }
  bool put(json v) {
    place(std::move(v));
    return true;
  }
  bool open(json v) {
    if (frames_.size() >= kMaxJsonDepth) {
      diag_.add(path(), "is nested more than " + std::to_string(kMaxJsonDepth) + " levels deep");
      failed_ = true;
      return false;
    }
    frames_.push_back({place(std::move(v)), {}, {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }

  Diagnostics& diag_;
  json root_;
  std::vector<Frame> frames_;
  bool failed_ = false;
  std::size_t error_position_ = 0;
  int error_id_ = 0;
  std::string error_what_;
};

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 1,
// column 2: " prefix: what it expected.
std::string reason_of(const std::string& what) {
  std::string r = what;
  if (const auto p = r.find("] "); p != std::string::npos) r = r.substr(p + 2);
  if (const auto p = r.find(": "); p != std::string::npos && r.rfind("parse error", 0) == 0) r = r.substr(p + 2);
  if (const auto p = r.find("; last read: "); p != std::string::npos) r = r.substr(0, p);
  return repair_utf8(r);
}

}  // namespace

std::string text_position(std::string_view text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
      column = 1;
    } else if ((c & 0xC0) != 0x80) {  // a continuation byte is part of the character before
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::optional<nlohmann::json> parse_json_text(std::string_view text, Diagnostics& diag) {
  const std::size_t before = diag.size();
  if (text.substr(0, 3) == "\xEF\xBB\xBF") {
    diag.add("", "starts with a byte order mark (EF BB BF); save it as UTF-8 without one");
    return std::nullopt;
  }
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    diag.add("", "has a NUL byte at " + text_position(text, nul) + "; JSON text cannot hold one");
    return std::nullopt;
  }
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    diag.add("", "is empty; a JSON value was expected");
    return std::nullopt;
  }
  Reader reader(diag);
  const bool ok = json::sax_parse(text.begin(), text.end(), &reader, json::input_format_t::json, /*strict=*/true);
  if (!ok && !reader.failed()) {
    // The byte nlohmann reports is the count read, so the one at fault is the one before it.
    const std::size_t at = reader.error_position() > 0 ? reader.error_position() - 1 : 0;
    if (reader.error_id() == 406) {
      diag.add("", "has a number too large to hold at " + text_position(text, at) +
                       " (more than about 1.8e308); use a number of a sensible size");
    } else if (const std::size_t bad = invalid_utf8_at(text); bad != kUtf8Valid && bad <= at) {
      diag.add("", "is not valid UTF-8 text: byte " + byte_hex(text, bad) + " at " + text_position(text, bad) +
                       " is not part of a character");
    } else {
      diag.add("", "is not valid JSON at " + text_position(text, at) + ": " + reason_of(reader.error_what()));
    }
  }
  if (diag.size() != before) return std::nullopt;
  return reader.take();
}

}  // namespace mortar
