# libFuzzer targets (LAHAUT_FUZZ=ON, clang only; tools/fuzz.sh builds them into build/fuzz).
# The top-level CMakeLists.txt compiles the whole tree with -fsanitize=fuzzer-no-link,address,undefined
# when LAHAUT_FUZZ is on, so the loaders are instrumented; only these executables link libFuzzer's main.
#   scene_toml_fuzz  bytes -> load_scene_string (toml++, extends, key table, validator) -> written back
#   mesh_FORMAT_fuzz bytes -> assets::load_mesh_from_memory with FORMAT's hint (assimp, one importer
#                    family per target: obj ply stl off gltf fbx dae 3ds); lahaut_assets only, no GL
# ctest (label fuzz) runs each once over its seed corpus, tests/fuzz_corpus/scene_toml/ and
# tests/fuzz_corpus/mesh/FORMAT/, so the corpus, which holds every input a fuzzer ever stopped on,
# stays clean.

add_executable(scene_toml_fuzz scene_toml_fuzz.cpp)
target_link_libraries(scene_toml_fuzz PRIVATE lahaut_physics_core)

# The mesh loader from lahaut_assets (no GL, no GLFW). Assimp and stb are Debian's shared libraries,
# not instrumented: the fuzzer sees their coverage only through the loader's own branches.
set(LAHAUT_MESH_FUZZ_FORMATS obj ply stl off gltf fbx dae 3ds)
foreach(format ${LAHAUT_MESH_FUZZ_FORMATS})
  add_executable(mesh_${format}_fuzz mesh_fuzz.cpp)
  target_compile_definitions(mesh_${format}_fuzz PRIVATE LAHAUT_FUZZ_FORMAT="${format}")
  target_link_libraries(mesh_${format}_fuzz PRIVATE lahaut_assets)
endforeach()

# Crash files (crash-<sha1>) land in the build directory, never in the source tree.
function(lahaut_fuzz_corpus_test target corpus)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_test(NAME ${target}_corpus COMMAND ${target} -runs=0 ${CMAKE_SOURCE_DIR}/tests/fuzz_corpus/${corpus})
  set_tests_properties(${target}_corpus PROPERTIES LABELS fuzz TIMEOUT 300
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tools/sanitizers/lsan.supp:print_suppressions=0")
endfunction()
lahaut_fuzz_corpus_test(scene_toml_fuzz scene_toml)
foreach(format ${LAHAUT_MESH_FUZZ_FORMATS})
  lahaut_fuzz_corpus_test(mesh_${format}_fuzz mesh/${format})
endforeach()
