// libFuzzer target: a language model server's answer. Any bytes, as the body of an answer from
// each protocol (OpenAI-compatible, Ollama, Anthropic) → extract_reply → check_reply against the
// paper's brick-wall scene. Never a crash, an exception or a sanitizer report.
#include <cstdint>
#include <string>

#include "mortar/llm/llm.hpp"
#include "mortar/llm/protocol.hpp"
#include "mortar/scene/scene_io.hpp"

namespace {
const mortar::scene::Scene& brick_wall() {
  static const mortar::scene::Scene s = [] {
    mortar::Diagnostics d;
    auto loaded = mortar::scene::load_scene_file(MORTAR_SOURCE_DIR "/examples/scenes/brick_wall.json", d);
    return std::move(*loaded);
  }();
  return s;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mortar;
  const std::string body(reinterpret_cast<const char*>(data), size);
  for (llm::Provider p : {llm::Provider::kOpenAi, llm::Provider::kOllama, llm::Provider::kAnthropic}) {
    auto reply = llm::extract_reply(p, body);
    if (!reply) continue;
    Diagnostics diag;
    (void)llm::check_reply(*reply, brick_wall(), diag);
  }
  (void)llm::error_text(body);
  return 0;
}
