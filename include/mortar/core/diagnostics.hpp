#pragma once
// The one diagnostics type of mortar: every problem found in an untrusted input (a scene file, a
// language model's reply) or in a plan about to be exported (the preflight), each with its
// severity, the field or object it is about (`objects[3].size`, `motions[7]`, `settings.speed`)
// and what is wrong in plain words. Errors reject the whole input; warnings are told and kept.
#include <string>
#include <vector>

namespace mortar {

struct Diagnostic {
  enum class Severity { kError, kWarning };
  Severity severity = Severity::kError;
  std::string path;     // the field or object it is about, e.g. "objects[3].size" ("" for the whole)
  std::string message;  // plain words: what is wrong and what is expected
};
std::string to_string(Diagnostic::Severity severity);

class Diagnostics {
 public:
  // An error about `path`.
  void add(std::string path, std::string message) {
    items_.push_back({Diagnostic::Severity::kError, std::move(path), std::move(message)});
  }
  // A warning about `path`: told to the user, not a reason to reject.
  void warn(std::string path, std::string message) {
    items_.push_back({Diagnostic::Severity::kWarning, std::move(path), std::move(message)});
  }
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  // No errors (warnings allowed).
  bool ok() const;
  // The messages of the errors, of the warnings, in order.
  std::vector<std::string> errors() const;
  std::vector<std::string> warnings() const;

  // "path: message" lines, prefixed with `source` ("scene.json:objects[3].size: ...").
  std::vector<std::string> lines(const std::string& source = "") const;
  // All problems in one sentence-like string, separated by "; ".
  std::string joined(const std::string& source = "") const;

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace mortar
