# Renderer tests. They need a display: ctest runs each executable under `xvfb-run -a` (Mesa's
# llvmpipe), and an executable run by hand without DISPLAY skips its GL tests (GTEST_SKIP).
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
  if(XVFB_RUN)
    # -f: the X authority file in the build tree, so xvfb-run has no temporary directory whose
    # cleanup could fail (it then exits 5 whatever the test did).
    add_test(NAME ${stem} COMMAND ${XVFB_RUN} -a -f ${CMAKE_CURRENT_BINARY_DIR}/${stem}.xauth
                                  $<TARGET_FILE:${stem}>)
  else()
    add_test(NAME ${stem} COMMAND ${stem})
  endif()
  set_tests_properties(${stem} PROPERTIES LABELS render TIMEOUT 180 ENVIRONMENT "${LAHAUT_GL_TEST_ENV}")
endforeach()
