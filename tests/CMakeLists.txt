# One test executable per *_test.cpp file, so a part can be built and run alone;
# every test is registered with ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# Under the asan preset, a test whose processes open an X display and a GL context (Mesa's
# llvmpipe) runs with LeakSanitizer off: the driver, unloaded at exit, leaks 112 bytes in two
# callocs that no suppression can name (its module is gone by the time LSan reports).
# AddressSanitizer's other checks and UBSan stay on. Release builds ignore the variable.
set(LAHAUT_GL_TEST_ENV "ASAN_OPTIONS=detect_leaks=0:strict_string_checks=1:check_initialization_order=1")

function(lahaut_tests folder)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  foreach(src ${test_sources})
    get_filename_component(stem ${src} NAME_WE)
    add_executable(${stem} ${src})
    set(libs ${ARGN})
    # The custom solver's tests need only lahaut_custom, so they build without Bullet.
    if(folder STREQUAL "physics" AND stem MATCHES "^custom_")
      set(libs lahaut_custom)
    endif()
    target_link_libraries(${stem} PRIVATE ${libs} GTest::gtest_main)
    target_include_directories(${stem} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${stem} PRIVATE LAHAUT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                              LAHAUT_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(${stem} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder})
  endforeach()
endfunction()

lahaut_tests(physics lahaut_physics)
lahaut_tests(assets lahaut_assets)  # the GL-free mesh and image loaders: no display needed
lahaut_tests(anim lahaut_anim lahaut_physics)

# The layers docs/architecture.md draws: every project include points down, GL-free layers include
# no GL header (a script over the sources, so it runs in every configuration).
add_test(NAME layers_include_down COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                                          -P ${CMAKE_CURRENT_SOURCE_DIR}/checks/layers.cmake)
set_tests_properties(layers_include_down PROPERTIES LABELS layers)
# The headless `lahaut` (what -DLAHAUT_GUI=OFF builds; lahaut_headless in every build) links no GL.
if(TARGET lahaut_headless)
  set(gui_exe "")
  if(LAHAUT_GUI)
    set(gui_exe "-DGUI=$<TARGET_FILE:lahaut>")
  endif()
  add_test(NAME headless_links_no_gl COMMAND ${CMAKE_COMMAND} -DHEADLESS=$<TARGET_FILE:lahaut_headless> ${gui_exe}
                                             -P ${CMAKE_CURRENT_SOURCE_DIR}/checks/links_no_gl.cmake)
  set_tests_properties(headless_links_no_gl PROPERTIES LABELS layers)
endif()
if(LAHAUT_GUI)
  add_subdirectory(render)
endif()
if(LAHAUT_APP)
  add_subdirectory(app)
  add_subdirectory(export)
endif()
