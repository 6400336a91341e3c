// libFuzzer target: session files (what `mortar studio` resumes and `mortar export --session`
// reads). Any bytes → the untrusted-JSON reader → session_from_json, which replays the recorded
// primitives through the planner. It must never crash, throw or trip a sanitizer.
#include <cstdint>
#include <string_view>

#include "mortar/core/json_text.hpp"
#include "mortar/session/session_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mortar;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Diagnostics diag;
  const auto j = parse_json_text(text, diag);
  if (!j) return 0;
  auto s = session::session_from_json(*j, diag, nullptr);
  if (s) (void)session::session_to_json(*s).dump();
  return 0;
}
