#include "mortar/studio/preview.hpp"

#include <fstream>

#include "assets.hpp"
#include "mortar/studio/views.hpp"

namespace mortar::studio {

namespace {

void replace_all(std::string& s, std::string_view what, std::string_view with) {
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + with.size())) {
    s.replace(at, what.size(), with);
  }
}

// Text that may sit inside <script>…</script> without ending it early.
std::string script_safe(std::string text) {
  replace_all(text, "</", "<\\/");
  return text;
}

}  // namespace

// The tags index.html loads its files with (web/src/index.html); the preview inlines them.
constexpr std::string_view kStyleTag = R"(<link rel="stylesheet" href="studio.css">)";
constexpr std::string_view kScriptTag = R"(<script src="studio.js"></script>)";

Expected<std::string> preview_html(const session::Session& session) {
  const internal::Asset* html = internal::find_asset("/index.html");
  const internal::Asset* css = internal::find_asset("/studio.css");
  const internal::Asset* js = internal::find_asset("/studio.js");
  if (!html || !css || !js || !internal::assets_built()) {
    return Error(ErrorCode::kUnavailable,
                 "This mortar was built without the studio page (node or `npm ci` in web/ was missing); "
                 "run `./dev build` and try again.");
  }
  std::string page(html->data);
  const std::size_t style_at = page.find(kStyleTag);
  const std::size_t script_at = page.find(kScriptTag);
  if (style_at == std::string::npos || script_at == std::string::npos || script_at < style_at) {
    return Error(ErrorCode::kInternal, "The studio page does not load studio.css and studio.js as expected.");
  }
  nlohmann::json data = {{"preview", true}, {"session", session_view(session)}, {"robot", robot_view(session.scene())},
                       {"meshes", meshes_view(session.scene())}};
  std::string script = "<script>window.MORTAR_PREVIEW = " + script_safe(data.dump()) + ";</script>\n<script>" +
                       script_safe(std::string(js->data)) + "</script>";
  std::string style = "<style>" + script_safe(std::string(css->data)) + "</style>";
  page.replace(script_at, kScriptTag.size(), script);
  page.replace(style_at, kStyleTag.size(), style);
  return page;
}

mortar::Status write_preview_file(const std::string& path, const session::Session& session) {
  auto page = preview_html(session);
  if (!page) return page.error();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return Error(ErrorCode::kUnavailable, "Cannot write the preview to '" + path + "'.");
  out << *page;
  out.close();
  if (!out) return Error(ErrorCode::kUnavailable, "Writing the preview to '" + path + "' failed.");
  return Ok{};
}

}  // namespace mortar::studio
