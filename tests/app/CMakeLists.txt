# Tests of the lahaut command as a user runs it: real processes, real exit codes, real output.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${test_sources})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  # lahaut_anim: the sandbox headers tested here include the animation layer's spec.
  target_link_libraries(${stem} PRIVATE lahaut_physics lahaut_anim GTest::gtest_main)
  target_include_directories(${stem} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${stem} PRIVATE LAHAUT_EXE="$<TARGET_FILE:lahaut>"
                                            LAHAUT_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
  add_dependencies(${stem} lahaut)
  gtest_discover_tests(${stem} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app)
endforeach()
