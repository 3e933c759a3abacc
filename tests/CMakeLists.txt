# One test executable per *_test.cpp file, so a part can be built and run alone;
# every test is registered with ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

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
lahaut_tests(anim lahaut_anim lahaut_physics)
if(LAHAUT_GUI)
  add_subdirectory(render)
endif()
if(LAHAUT_APP)
  add_subdirectory(app)
endif()
