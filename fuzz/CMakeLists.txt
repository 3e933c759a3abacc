# libFuzzer targets (LAHAUT_FUZZ=ON, clang only; tools/fuzz.sh builds them into build/fuzz).
# The top-level CMakeLists.txt compiles the whole tree with -fsanitize=fuzzer-no-link,address,undefined
# when LAHAUT_FUZZ is on, so the loaders are instrumented; only these executables link libFuzzer's main.
#   scene_toml_fuzz  bytes -> load_scene_string (toml++, extends, key table, validator) -> written back
#   mesh_load_fuzz   bytes -> a file -> render::load_mesh (assimp); CPU only, no GL
# ctest (label fuzz) runs each once over its seed corpus, tests/fuzz_corpus/{scene_toml,mesh}/, so the
# corpus, which holds every input a fuzzer ever stopped on, stays clean.
find_package(assimp REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)  # the loader decodes the textures it names
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)  # texture.cpp's GL half, never called here

add_executable(scene_toml_fuzz scene_toml_fuzz.cpp)
target_link_libraries(scene_toml_fuzz PRIVATE lahaut_physics_core)

# The mesh loader without lahaut_render (GL, GLFW): mesh_loader.cpp, assets.cpp and texture.cpp,
# whose load_image (stb) checks a mesh's textures; its GL functions link against epoxy but are
# never called, so no GL context is needed.
# (Assimp and stb are Debian's shared libraries, not instrumented: the fuzzer sees their coverage
# only through the loader's own branches.)
add_executable(mesh_load_fuzz mesh_load_fuzz.cpp ${CMAKE_SOURCE_DIR}/render/mesh_loader.cpp
                              ${CMAKE_SOURCE_DIR}/render/assets.cpp ${CMAKE_SOURCE_DIR}/render/texture.cpp)
target_link_libraries(mesh_load_fuzz PRIVATE lahaut_physics_core assimp::assimp PkgConfig::STB PkgConfig::EPOXY)

# Crash files (crash-<sha1>) land in the build directory, never in the source tree.
function(lahaut_fuzz_corpus_test target corpus)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_test(NAME ${target}_corpus COMMAND ${target} -runs=0 ${CMAKE_SOURCE_DIR}/tests/fuzz_corpus/${corpus})
  set_tests_properties(${target}_corpus PROPERTIES LABELS fuzz TIMEOUT 300
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tools/sanitizers/lsan.supp:print_suppressions=0")
endfunction()
lahaut_fuzz_corpus_test(scene_toml_fuzz scene_toml)
lahaut_fuzz_corpus_test(mesh_load_fuzz mesh)
