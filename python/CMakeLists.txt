# The `lahaut` Python module (pybind11, numpy): a binding over app/sim's Simulation and the
# physics' scene table. It links lahaut_sim and the physics libraries only, never GL. Built for
# Debian's /usr/bin/python3 (whose numpy, pytest and Dask are Debian's packages) into
# <build>/python, which is what a user puts on PYTHONPATH (docs/python.md).
#
# Not in sanitizer builds (the asan preset): the module would need libasan preloaded into the
# interpreter and LeakSanitizer turned off for Python's own allocations; the C++ code it binds is
# covered there by the GoogleTest suite.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the interpreter the module is built for")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG REQUIRED)

# Static libraries linked into a shared module must be position-independent.
set_target_properties(lahaut_physics_core lahaut_custom lahaut_bullet lahaut_physics lahaut_anim lahaut_assets
                      lahaut_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation (it serialises the link on a 2-core machine for no
# measurable gain: the time is in the static libraries, compiled as for the lahaut command).
pybind11_add_module(lahaut_python MODULE NO_EXTRAS ${PYTHON_SOURCES})
set_target_properties(lahaut_python PROPERTIES OUTPUT_NAME lahaut
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(lahaut_python PRIVATE lahaut_sim Python3::NumPy)
# The stub beside the module, so editors and type checkers find it on the same PYTHONPATH.
add_custom_command(TARGET lahaut_python POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/lahaut.pyi
                           ${CMAKE_BINARY_DIR}/python/lahaut.pyi)

# The pytest suite (python/tests), one ctest entry per file so `ctest -j` runs them side by side.
# It runs the built `lahaut` (the headless one: the same step, no display) to compare against.
if(LAHAUT_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE lahaut_no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(lahaut_no_pytest)
    message(WARNING "python3-pytest is not installed: the Python module's tests are not registered "
                    "(tools/setup.sh test installs it)")
  else()
    file(GLOB PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
    foreach(test_file ${PYTHON_TESTS})
      get_filename_component(stem ${test_file} NAME_WE)
      add_test(NAME python_${stem}
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
               WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
      set_tests_properties(python_${stem} PROPERTIES LABELS python ENVIRONMENT
                           "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LAHAUT_EXE=$<TARGET_FILE:lahaut_headless>")
    endforeach()
  endif()
endif()

# The module links no GL, as the headless `lahaut` does (the same ldd check).
if(LAHAUT_TESTS)
  add_test(NAME python_module_links_no_gl
           COMMAND ${CMAKE_COMMAND} -DHEADLESS=$<TARGET_FILE:lahaut_python>
                   -P ${CMAKE_SOURCE_DIR}/tests/checks/links_no_gl.cmake)
  set_tests_properties(python_module_links_no_gl PROPERTIES LABELS "layers;python")
endif()

# _lahaut_render: lahaut.render's drawing, a module apart so that `lahaut` links no GL; only
# where the renderer is built (LAHAUT_GUI).
if(TARGET lahaut_render)
  set_target_properties(lahaut_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
  pybind11_add_module(lahaut_python_render MODULE NO_EXTRAS ${CMAKE_CURRENT_SOURCE_DIR}/render/render_binding.cpp
                      ${CMAKE_CURRENT_SOURCE_DIR}/src/arguments.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/errors.cpp)
  set_target_properties(lahaut_python_render PROPERTIES OUTPUT_NAME _lahaut_render
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  target_link_libraries(lahaut_python_render PRIVATE lahaut_render lahaut_sim)
  add_dependencies(lahaut_python lahaut_python_render)
endif()
