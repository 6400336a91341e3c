// libFuzzer target: the studio's whole HTTP layer without a socket. Any bytes, as what one
// client sent on a connection → cpp-httplib's parser → the access rules → the API (sessions in
// a temporary folder) → the bytes written back. Never a crash, an exception or a sanitizer
// report; every answer is an HTTP response.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "mortar/scene/scene_io.hpp"
#include "mortar/studio/server.hpp"
#include "mortar/studio/studio.hpp"

namespace {

struct Fixture {
  Fixture() {
    dir = (std::filesystem::temp_directory_path() / ("mortar_fuzz_http_" + std::to_string(::getpid()))).string();
    std::filesystem::remove_all(dir);
    mortar::Diagnostics d;
    auto s = mortar::scene::load_scene_file(MORTAR_SOURCE_DIR "/examples/scenes/brick_wall.json", d);
    mortar::studio::StudioConfig c;
    c.sessions_dir = dir;
    studio = std::make_unique<mortar::studio::Studio>(std::move(*s), c);
    (void)studio->open();
    server = std::make_unique<mortar::studio::Server>(*studio, mortar::studio::ServerOptions{"127.0.0.1", 8080, ""});
  }
  ~Fixture() { std::filesystem::remove_all(dir); }
  std::string dir;
  std::unique_ptr<mortar::studio::Studio> studio;
  std::unique_ptr<mortar::studio::Server> server;
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::string out = fixture().server->serve_bytes(bytes);
  if (!out.empty() && out.rfind("HTTP/1.1 ", 0) != 0) std::abort();  // whatever comes back is HTTP
  return 0;
}
