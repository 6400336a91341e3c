#include "mortar/core/json_file.hpp"

#include <fstream>
#include <sstream>

#include "mortar/core/json_text.hpp"

namespace mortar {

std::optional<nlohmann::json> read_json_file(const std::string& path, Diagnostics& diag) {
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
