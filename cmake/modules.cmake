# tensegrone_module(NAME [DEPS mod...] [PUBLIC_DEPS tgt...] [PRIVATE_DEPS tgt...] [PRIVATE_INCLUDES dir...])
# One static library per folder src/tensegrone/NAME, so the walls between modules are link-time facts.
# NAME/detail/ holds the module's internal headers (and their sources): built, never installed.
set(TENSEGRONE_MODULES "")
# With TENSEGRONE_PCH, what every module's files share (core is below every module: docs/architecture.md).
set(TENSEGRONE_PCH_HEADERS <algorithm> <cmath> <limits> <map> <memory> <optional> <set> <sstream> <string>
  <vector> <Eigen/Core> <Eigen/Geometry> <tensegrone/core/error.hpp> <tensegrone/core/math.hpp>)
function(tensegrone_module name)
  cmake_parse_arguments(M "" "" "DEPS;PUBLIC_DEPS;PRIVATE_DEPS;PRIVATE_INCLUDES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/tensegrone/${name}/*.cpp
    ${PROJECT_SOURCE_DIR}/src/tensegrone/${name}/detail/*.cpp)
  set(target tensegrone_${name})
  if(NOT sources)  # a module whose sources are not written yet still links
    set(sources ${PROJECT_SOURCE_DIR}/cmake/empty.cpp)
  endif()
  add_library(${target} STATIC ${sources})
  add_library(tensegrone::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:include>)
  target_compile_options(${target} PRIVATE ${TENSEGRONE_WARNINGS})
  foreach(dep ${M_DEPS})
    target_link_libraries(${target} PUBLIC tensegrone_${dep})
  endforeach()
  target_link_libraries(${target} PUBLIC ${M_PUBLIC_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  if(M_PRIVATE_INCLUDES)
    target_include_directories(${target} SYSTEM PRIVATE ${M_PRIVATE_INCLUDES})
  endif()
  list(LENGTH sources n)
  if(TENSEGRONE_PCH AND n GREATER_EQUAL 4)  # below 4 files the header costs gcc more than it saves
    target_precompile_headers(${target} PRIVATE ${TENSEGRONE_PCH_HEADERS})
  endif()
  list(APPEND TENSEGRONE_MODULES ${target})
  set(TENSEGRONE_MODULES ${TENSEGRONE_MODULES} PARENT_SCOPE)
endfunction()
