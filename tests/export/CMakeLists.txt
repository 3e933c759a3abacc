# The export's tests: `lahaut export` run as a user runs it, its files read back by real clients:
# Debian's tinygltf (export_command_test), the Khronos glTF-Validator and three.js's GLTFLoader
# under node (export_clients_test: npm packages installed into the build by the
# export_node_clients fixture, tools/node_clients.sh), and Blender's own importer
# (export_blender_test). A missing client is a skip locally and a failure under CI=true.
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json REQUIRED)
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(node_clients ${CMAKE_BINARY_DIR}/node_clients)
find_program(NPM_EXECUTABLE npm)
if(NPM_EXECUTABLE)
  add_test(NAME export_node_clients COMMAND ${CMAKE_SOURCE_DIR}/tools/node_clients.sh ${node_clients})
else()  # the clients test then skips (or fails under CI) with its own message
  add_test(NAME export_node_clients COMMAND ${CMAKE_COMMAND} -E echo "npm not found: the node clients are not installed")
endif()
set_tests_properties(export_node_clients PROPERTIES FIXTURES_SETUP node_clients LABELS export TIMEOUT 600)
foreach(src ${test_sources})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  target_link_libraries(${stem} PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json GTest::gtest_main)
  target_include_directories(${stem} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${stem} PRIVATE LAHAUT_EXE="$<TARGET_FILE:lahaut>"
                                            LAHAUT_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
                                            LAHAUT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                            LAHAUT_EXPORT_TESTS="${CMAKE_CURRENT_SOURCE_DIR}"
                                            LAHAUT_NODE_MODULES="${node_clients}/node_modules")
  add_dependencies(${stem} lahaut)
  set(props LABELS export)
  if(stem STREQUAL "export_clients_test")
    list(APPEND props FIXTURES_REQUIRED node_clients)
  endif()
  gtest_discover_tests(${stem} DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
endforeach()
