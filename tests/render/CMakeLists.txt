# Renderer tests. They need a display: ctest runs each test case under `xvfb-run -a` (Mesa's
# llvmpipe), and an executable run by hand without DISPLAY skips its GL tests (a failure when
# CI is set).
find_program(XVFB_RUN xvfb-run)
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${test_sources})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  # The hand-written solver only: a scene stepped for a picture does not need Bullet.
  target_link_libraries(${stem} PRIVATE lahaut_render lahaut_custom GTest::gtest_main)
  if(stem MATCHES "anim")  # the animation layer's own output, drawn
    target_link_libraries(${stem} PRIVATE lahaut_anim)
  endif()
  target_include_directories(${stem} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${stem} PRIVATE LAHAUT_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
  if(TARGET lahaut AND stem MATCHES "command")  # tests of the `lahaut` binary itself
    target_compile_definitions(${stem} PRIVATE LAHAUT_EXE="$<TARGET_FILE:lahaut>")
    add_dependencies(${stem} lahaut)
  endif()
  # One ctest case per test case (each pass, failure and skip shows), each run under its own
  # Xvfb by run_under_xvfb.sh; without xvfb-run they run as they are and skip without a display
  # (fail under CI: skip_or_fail.hpp).
  if(XVFB_RUN)
    set_target_properties(${stem} PROPERTIES CROSSCOMPILING_EMULATOR ${CMAKE_CURRENT_SOURCE_DIR}/run_under_xvfb.sh)
  endif()
  gtest_discover_tests(${stem} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS render TIMEOUT 180 ENVIRONMENT "${LAHAUT_GL_TEST_ENV}")
endforeach()
