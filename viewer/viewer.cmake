# The viewer's JavaScript bundle: `npm ci` (three.js and esbuild, pinned by viewer/package-lock.json) in
# the build tree, then viewer/build.mjs bundles viewer/src with three.js into one IIFE and writes it as a
# C++ source compiled into tensegrone_viz (tensegrone::viz::viewerBundle()). Without node/npm the
# library still builds, with an empty bundle, and `tensegrone view` says so.
set(TENSEGRONE_VIEWER_DIR ${PROJECT_SOURCE_DIR}/viewer)
set(TENSEGRONE_VIEWER_BUILD ${CMAKE_BINARY_DIR}/viewer)
set(TENSEGRONE_VIEWER_CPP ${TENSEGRONE_VIEWER_BUILD}/viewer_bundle.cpp)
file(MAKE_DIRECTORY ${TENSEGRONE_VIEWER_BUILD})
find_program(TENSEGRONE_NODE node)
find_program(TENSEGRONE_NPM npm)

if(TENSEGRONE_NODE AND TENSEGRONE_NPM)
  file(GLOB TENSEGRONE_VIEWER_JS CONFIGURE_DEPENDS ${TENSEGRONE_VIEWER_DIR}/src/*.js)
  set(stamp ${TENSEGRONE_VIEWER_BUILD}/npm-ci.stamp)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${TENSEGRONE_VIEWER_DIR}/package.json
            ${TENSEGRONE_VIEWER_DIR}/package-lock.json ${TENSEGRONE_VIEWER_BUILD}
    COMMAND ${TENSEGRONE_NPM} ci --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS ${TENSEGRONE_VIEWER_DIR}/package.json ${TENSEGRONE_VIEWER_DIR}/package-lock.json
    WORKING_DIRECTORY ${TENSEGRONE_VIEWER_BUILD}
    COMMENT "viewer: npm ci (three.js, esbuild)" VERBATIM)
  add_custom_command(OUTPUT ${TENSEGRONE_VIEWER_CPP}
    COMMAND ${TENSEGRONE_NODE} ${TENSEGRONE_VIEWER_DIR}/build.mjs ${TENSEGRONE_VIEWER_DIR}
            ${TENSEGRONE_VIEWER_BUILD}/node_modules ${TENSEGRONE_VIEWER_CPP}
    DEPENDS ${stamp} ${TENSEGRONE_VIEWER_DIR}/build.mjs ${TENSEGRONE_VIEWER_JS}
    COMMENT "viewer: bundle three.js and viewer/src into viewer_bundle.cpp" VERBATIM)
else()
  message(WARNING "node/npm not found: tensegrone view will refuse to write pages (no three.js bundle)")
  file(WRITE ${TENSEGRONE_VIEWER_CPP} "#include \"tensegrone/viz/bundle.hpp\"\n"
    "namespace tensegrone::viz {\nstd::string viewerBundle() { return {}; }\n"
    "std::string viewerThreeVersion() { return {}; }\n}  // namespace tensegrone::viz\n")
endif()
target_sources(tensegrone_viz PRIVATE ${TENSEGRONE_VIEWER_CPP})
# viz reads roadmap JSON and writes the page's scene JSON with nlohmann-json, as io does (header-only).
target_link_libraries(tensegrone_viz PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
