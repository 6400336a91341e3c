#pragma once
// The page's files, built from web/ by CMake and embedded in the binary (studio_assets.cpp is
// generated in the build directory).
#include <string_view>

namespace mortar::studio::internal {

struct Asset {
  std::string_view path;          // "/studio.js"
  std::string_view content_type;  // "application/javascript; charset=utf-8"
  std::string_view data;
  std::string_view etag;          // "\"<SHA-256 of data>\""
  std::string_view brotli;        // data compressed at build time; empty when it is not
  std::string_view gzip;
};

// The asset served at `path` ("/" is "/index.html"), or null.
const Asset* find_asset(std::string_view path);
// False when the page could not be built (no node, or `npm ci` not run in web/): the assets
// are then a page that says how to build it.
bool assets_built();

}  // namespace mortar::studio::internal
