# The Python package `tensegrone` (docs/python.md): the pybind11 extension _tensegrone beside the
# pure-Python modules, laid out in ${CMAKE_BINARY_DIR}/python/tensegrone so that
# PYTHONPATH=build/python imports it from the build tree.
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's python3 (with python3-numpy and python3-dev), not another python3 first on PATH.
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the extension is built for")
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module NumPy)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "The Python package needs python3-dev, python3-numpy and pybind11-dev "
    "(scripts/install-deps.sh installs them); -DTENSEGRONE_PYTHON=OFF builds without it")
endif()

set(package_dir ${CMAKE_BINARY_DIR}/python/tensegrone)
file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimization (the libraries are not built with it; a faster link).
pybind11_add_module(tensegrone_python NO_EXTRAS ${binding_sources})
set_target_properties(tensegrone_python PROPERTIES OUTPUT_NAME _tensegrone
  LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_compile_options(tensegrone_python PRIVATE ${TENSEGRONE_WARNINGS})
target_link_libraries(tensegrone_python PRIVATE tensegrone)
# No precompiled header here: gcc 12 then reports a maybe-uninitialized inside pybind11's Eigen caster
# (a false positive the normal build keeps inside the system headers).

# The pure-Python modules are copied next to the extension on every build.
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tensegrone/*.py)
set(copied "")
foreach(src ${package_sources})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name} DEPENDS ${src}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${package_dir}/${name} VERBATIM)
  list(APPEND copied ${package_dir}/${name})
endforeach()
add_custom_target(tensegrone_python_package ALL DEPENDS ${copied})
add_dependencies(tensegrone_python tensegrone_python_package)

set(TENSEGRONE_PYTHON_INSTALL_DIR
  "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where `cmake --install` puts the tensegrone Python package (relative to the prefix)")
install(TARGETS tensegrone_python LIBRARY DESTINATION ${TENSEGRONE_PYTHON_INSTALL_DIR}/tensegrone)
install(FILES ${package_sources} DESTINATION ${TENSEGRONE_PYTHON_INSTALL_DIR}/tensegrone)

if(TENSEGRONE_TESTS)
  # pytest exits 5 when it collects no test: ctest counts that as a failure, as it should.
  add_test(NAME python.pytest
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # COST: among the longest tests, so it starts first under ctest -j (tests/costs.cmake).
  set_tests_properties(python.pytest PROPERTIES LABELS python COST 21
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;TENSEGRONE_CLI=$<TARGET_FILE:tensegrone_cli>;MPLBACKEND=Agg")
  add_dependencies(tensegrone_python tensegrone_cli)  # the tests compare with the CLI
endif()
