#include "mortar/core/diagnostics.hpp"

#include <algorithm>

namespace mortar {

std::string to_string(Diagnostic::Severity severity) {
  return severity == Diagnostic::Severity::kError ? "error" : "warning";
}

bool Diagnostics::ok() const {
  return std::none_of(items_.begin(), items_.end(),
                      [](const Diagnostic& d) { return d.severity == Diagnostic::Severity::kError; });
}

std::vector<std::string> Diagnostics::errors() const {
  std::vector<std::string> out;
  for (const auto& d : items_)
    if (d.severity == Diagnostic::Severity::kError) out.push_back(d.message);
  return out;
}

std::vector<std::string> Diagnostics::warnings() const {
  std::vector<std::string> out;
  for (const auto& d : items_)
    if (d.severity == Diagnostic::Severity::kWarning) out.push_back(d.message);
  return out;
}

std::vector<std::string> Diagnostics::lines(const std::string& source) const {
  std::vector<std::string> out;
  out.reserve(items_.size());
  for (const auto& d : items_) {
    std::string line = source;
    if (!source.empty() && !d.path.empty()) line += ":";
    line += d.path;
    if (!line.empty()) line += ": ";
    line += d.message;
    out.push_back(std::move(line));
  }
  return out;
}

std::string Diagnostics::joined(const std::string& source) const {
  std::string out;
  for (const auto& l : lines(source)) {
    if (!out.empty()) out += "; ";
    out += l;
  }
  return out;
}

}  // namespace mortar
