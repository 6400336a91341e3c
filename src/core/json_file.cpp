#include "mortar/core/json_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mortar/core/json_text.hpp"

namespace mortar {

std::optional<nlohmann::json> read_json_file(const std::string& path, Diagnostics& diag) {
  // A folder opens as a stream on Linux and reads as nothing: say what it is.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    diag.add("", "is a folder, not a file");
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diag.add("", "cannot open the file (does it exist, and may it be read?)");
    return std::nullopt;
  }
  std::stringstream buf;
  buf << in.rdbuf();
  if (in.bad()) {
    diag.add("", "cannot be read (is it a folder, or on a failing disk?)");
    return std::nullopt;
  }
  return parse_json_text(buf.str(), diag);
}

}  // namespace mortar
