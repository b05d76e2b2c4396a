find_package(GTest REQUIRED)
include(GoogleTest)
set(test_definitions TENSEGRONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TENSEGRONE_CLI="$<TARGET_FILE:tensegrone_cli>")
# With TENSEGRONE_PCH and clang, one precompiled header for every test program (they are compiled with the
# same flags): gtest, gmock and the project's headers that the tests include most. Not with gcc, whose
# header (230 MB) costs a test file about as much CPU to load as it saves (docs/benchmarks.md `## CI`).
set(tests_pch OFF)
if(TENSEGRONE_PCH AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(tests_pch ON)
  add_library(tensegrone_tests_pch OBJECT ${PROJECT_SOURCE_DIR}/cmake/empty.cpp)
  target_link_libraries(tensegrone_tests_pch PRIVATE tensegrone GTest::gtest GTest::gmock)
  target_compile_options(tensegrone_tests_pch PRIVATE ${TENSEGRONE_WARNINGS})
  target_compile_definitions(tensegrone_tests_pch PRIVATE ${test_definitions})
  target_precompile_headers(tensegrone_tests_pch PRIVATE <gtest/gtest.h> <gmock/gmock.h> ${TENSEGRONE_PCH_HEADERS}
    <chrono> <cstdio> <filesystem> <fstream> <functional> <regex> <nlohmann/json.hpp>
    <tensegrone/core/random.hpp> <tensegrone/io/plan_json.hpp> <tensegrone/io/scenario_yaml.hpp>
    <tensegrone/planner/joint_planner.hpp> <tensegrone/tensegrity/geometry.hpp>
    <tensegrone/verify/plan_check.hpp> <tensegrone/world/shapes.hpp> <tensegrone/world/world.hpp>)
endif()
# One test program per module folder tests/<module>/, linked to that module only (and what it may use).
file(GLOB module_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${module_dirs})
  get_filename_component(module ${dir} NAME)
  if(NOT IS_DIRECTORY ${dir} OR module STREQUAL "data" OR module STREQUAL "consumer")
    continue()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT sources)
    continue()
  endif()
  set(target test_${module})
  add_executable(${target} ${sources})
  target_compile_options(${target} PRIVATE ${TENSEGRONE_WARNINGS})
  if(tests_pch)
    target_precompile_headers(${target} REUSE_FROM tensegrone_tests_pch)
  endif()
  if(TARGET tensegrone_${module})
    # Tests may load scenario files, so io comes along with the module under test.
    target_link_libraries(${target} PRIVATE tensegrone_${module} tensegrone_io)
  else()
    target_link_libraries(${target} PRIVATE tensegrone)
  endif()
  target_link_libraries(${target} PRIVATE GTest::gtest_main GTest::gmock)
  add_dependencies(${target} tensegrone_cli)  # some tests run the CLI: never a stale one
  target_compile_definitions(${target} PRIVATE ${test_definitions})
  gtest_discover_tests(${target} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${module})
endforeach()
# The longest tests start first under ctest -j (tests/costs.cmake), also on a clean tree.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/costs.cmake
  "set(TENSEGRONE_COSTS_SANITIZED ${TENSEGRONE_SANITIZE})\ninclude(${CMAKE_CURRENT_SOURCE_DIR}/costs.cmake)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/costs.cmake)
