cmake_minimum_required(VERSION 3.25)
project(tensegrone VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(TENSEGRONE_TESTS "Build the tests" ON)
option(TENSEGRONE_BENCH "Build the benchmarks" ON)
option(TENSEGRONE_PEERS "Build the OMPL peer benchmarks when OMPL is found" ON)
option(TENSEGRONE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TENSEGRONE_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(TENSEGRONE_OCTOMAP "Read and write OctoMap maps and build occupancy from clouds (liboctomap-dev; docs/maps.md)" ON)
option(TENSEGRONE_PYTHON "Build the Python package (pybind11; docs/python.md)" ON)
# Precompiled headers (the standard library, Eigen, gtest, CLI11, pybind11 and the most included headers
# of the project): most of a file's compile is parsing those (docs/benchmarks.md `## CI`). For builds
# from scratch without ccache (CI: .ci/run); off by default, since ccache does not cache a compile that
# uses a precompiled header unless told to (sloppiness pch_defines,time_macros).
option(TENSEGRONE_PCH "Precompile the headers every file includes (builds from scratch, CI)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)  # Debian reports 1.4.2 for 1.4.3: ask for no version
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of the files a plan names
find_package(CLI11 REQUIRED)
find_path(LBFGSPP_INCLUDE_DIR LBFGS.h REQUIRED)
include(cmake/mujoco.cmake)
# OctoMap 1.9 (liboctomap-dev) for maps, docs/maps.md: on by default, off only when asked.
set(TENSEGRONE_OCTOMAP_LIBS "")
if(TENSEGRONE_OCTOMAP)
  find_package(octomap QUIET)
  if(NOT octomap_FOUND)
    message(FATAL_ERROR "OctoMap not found: install liboctomap-dev (scripts/install-deps.sh), or configure with "
      "-DTENSEGRONE_OCTOMAP=OFF to build without .bt/.ot maps and without clouds' free space (docs/maps.md)")
  endif()
  message(STATUS "OctoMap ${OCTOMAP_VERSION}: maps from .bt/.ot files and point clouds")
  set(TENSEGRONE_OCTOMAP_LIBS ${OCTOMAP_LIBRARIES})
endif()  # MuJoCo 2.2.2 (libmujoco-dev) for sim, docs/sim.md

# Determinism (docs/architecture.md): no fused multiply-add, no fast-math, no -march=native.
set(TENSEGRONE_WARNINGS -Wall -Wextra -Wpedantic -Werror)
add_compile_options(-ffp-contract=off)
if(TENSEGRONE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  # GCC 12's maybe-uninitialized analysis gives false positives under -fsanitize (inside std::regex and
  # std::function); the Release build keeps the warning as an error.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/modules.cmake)

# The pipeline, module by module; each may use only the modules to its left (docs/architecture.md;
# scripts/module-graph.sh --check holds the #include lines to the same walls).
tensegrone_module(core PUBLIC_DEPS Eigen3::Eigen)
tensegrone_module(world DEPS core PRIVATE_DEPS ${TENSEGRONE_OCTOMAP_LIBS})
tensegrone_module(tensegrity DEPS core)
tensegrone_module(roadmap DEPS core world PRIVATE_DEPS $<BUILD_INTERFACE:nanoflann::nanoflann>)
tensegrone_module(aerial DEPS core world PRIVATE_INCLUDES ${LBFGSPP_INCLUDE_DIR})
tensegrone_module(rolling DEPS core world tensegrity PRIVATE_DEPS $<BUILD_INTERFACE:nanoflann::nanoflann>)
tensegrone_module(planner DEPS core world tensegrity roadmap aerial rolling)
tensegrone_module(verify DEPS core world tensegrity)
tensegrone_module(io DEPS core PRIVATE_DEPS yaml-cpp OpenSSL::Crypto
  $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> ${TENSEGRONE_OCTOMAP_LIBS})
if(TENSEGRONE_OCTOMAP)
  foreach(m world io)
    target_compile_definitions(tensegrone_${m} PRIVATE TENSEGRONE_HAVE_OCTOMAP)
    target_include_directories(tensegrone_${m} SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  endforeach()
endif()
tensegrone_module(viz DEPS core world tensegrity io PRIVATE_DEPS $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# The MuJoCo tensegrone that executes plans (docs/sim.md); below the planner, beside verify.
tensegrone_module(sim DEPS core world tensegrity io PRIVATE_DEPS mujoco::mujoco)
# The closed-loop executive (docs/execute.md): above the planner and the simulator.
tensegrone_module(execute DEPS core world tensegrity roadmap aerial rolling planner io sim)
# Scenario suites of docs/suites.md (tensegrone generate): checked with verify's scenario rules.
tensegrone_module(generate DEPS core world tensegrity verify)

add_library(tensegrone INTERFACE)
target_link_libraries(tensegrone INTERFACE ${TENSEGRONE_MODULES})
add_library(tensegrone::tensegrone ALIAS tensegrone)

file(GLOB TENSEGRONE_APP_SOURCES CONFIGURE_DEPENDS apps/tensegrone/*.cpp)
add_executable(tensegrone_cli ${TENSEGRONE_APP_SOURCES})
set_target_properties(tensegrone_cli PROPERTIES OUTPUT_NAME tensegrone)
target_compile_options(tensegrone_cli PRIVATE ${TENSEGRONE_WARNINGS})
target_compile_definitions(tensegrone_cli PRIVATE TENSEGRONE_VERSION="${PROJECT_VERSION}")
target_link_libraries(tensegrone_cli PRIVATE tensegrone CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TENSEGRONE_PCH)
  target_precompile_headers(tensegrone_cli PRIVATE apps/tensegrone/command.hpp <nlohmann/json.hpp>
    ${TENSEGRONE_PCH_HEADERS} <tensegrone/io/files.hpp> <tensegrone/io/scenario_yaml.hpp>
    <tensegrone/world/world.hpp>)
endif()

# The viewer's JavaScript bundle (three.js from npm) is made at build time; viewer/viewer.cmake owns that.
include(viewer/viewer.cmake OPTIONAL)

if(TENSEGRONE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TENSEGRONE_BENCH)
  add_subdirectory(bench)
endif()
if(TENSEGRONE_FUZZ)
  add_subdirectory(fuzz)
endif()
# An extension built with sanitizers cannot load into a plain python3: the package is a Release-build part.
if(TENSEGRONE_PYTHON AND NOT TENSEGRONE_SANITIZE)
  add_subdirectory(python)
endif()

include(cmake/install.cmake)
