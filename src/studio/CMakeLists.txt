# mortar::studio: the studio's JSON API, the HTTP server (cpp-httplib), the preview file, and
# the page from web/ (three.js, bundled with esbuild) embedded in the binary.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

set(web_src ${PROJECT_SOURCE_DIR}/web)
set(web_out ${CMAKE_CURRENT_BINARY_DIR}/web)
set(web_files ${web_out}/index.html ${web_out}/studio.js ${web_out}/studio.css ${web_out}/studio.js.br
              ${web_out}/studio.js.gz)
find_program(MORTAR_NODE node)
if(MORTAR_NODE AND EXISTS ${web_src}/node_modules/three/package.json
   AND EXISTS ${web_src}/node_modules/esbuild/package.json)
  set(page_built 1)
else()
  set(page_built 0)
endif()
# Changes (and so rebuilds the page) only when the page becomes buildable or stops being so: the
# placeholder written while node_modules was missing would otherwise look newer than the sources.
set(page_mode ${CMAKE_CURRENT_BINARY_DIR}/page_mode.txt)
file(CONFIGURE OUTPUT ${page_mode} CONTENT "page built: ${page_built}\n")
if(page_built)
  file(GLOB web_inputs CONFIGURE_DEPENDS ${web_src}/src/*)
  add_custom_command(OUTPUT ${web_files}
    COMMAND ${MORTAR_NODE} ${web_src}/build.mjs --out ${web_out}
    DEPENDS ${web_src}/build.mjs ${web_inputs} ${web_src}/package-lock.json ${page_mode}
    WORKING_DIRECTORY ${web_src}
    COMMENT "Bundling the studio page (web/, three.js) with esbuild"
    VERBATIM)
else()
  message(WARNING "The studio page (web/) cannot be built: node or web/node_modules is missing. "
                  "Run ./dev deps (it runs npm ci in web/) and configure again; until then "
                  "`mortar studio` serves a page that says so.")
  file(WRITE ${web_out}/index.html
    "<!doctype html><meta charset=utf-8><title>mortar studio</title><p>This mortar was built "
    "without the studio page: run <code>./dev deps</code> (npm ci in web/), then build again.</p>\n")
  file(WRITE ${web_out}/studio.js "")
  file(WRITE ${web_out}/studio.css "")
  file(WRITE ${web_out}/studio.js.br "")
  file(WRITE ${web_out}/studio.js.gz "")
endif()

set(assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/studio_assets.cpp)
add_custom_command(OUTPUT ${assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DWEB_OUT=${web_out} -DOUT=${assets_cpp} -DBUILT=${page_built}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${web_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake ${page_mode}
  COMMENT "Embedding the studio page"
  VERBATIM)
set_source_files_properties(${assets_cpp} PROPERTIES OBJECT_DEPENDS "${web_files}")

mortar_module(studio
  SOURCES studio.cpp errors.cpp views.cpp preview.cpp access.cpp http_connections.cpp server.cpp archive.cpp
          export_view.cpp ${assets_cpp}
  DEPENDS mortar::session mortar::robot mortar::export)
target_link_libraries(mortar_studio PRIVATE PkgConfig::HTTPLIB)
