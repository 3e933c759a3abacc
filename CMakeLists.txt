cmake_minimum_required(VERSION 3.25)
project(lahaut VERSION 0.1 LANGUAGES CXX)

# Every dependency comes from Debian's packages through find_package/pkg-config: nothing is vendored.
option(LAHAUT_APP "Build the lahaut command" ON)
option(LAHAUT_GUI "Build the renderer and the sandbox (GLFW, epoxy, imgui); OFF: a lahaut that links no GL" ON)
option(LAHAUT_TESTS "Build the GoogleTest suite" ON)
option(LAHAUT_BENCH "Build the Google Benchmark microbenchmarks" ON)
# The Python module (python/): off in sanitizer builds, where an interpreter would need the
# sanitizer runtime preloaded (python/CMakeLists.txt says why it is left out there).
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(lahaut_python_default OFF)
else()
  set(lahaut_python_default ON)
endif()
option(LAHAUT_PYTHON "Build the lahaut Python module (pybind11, numpy) and its pytest suite" ${lahaut_python_default})
option(LAHAUT_FUZZ "Build the libFuzzer targets in fuzz/ (clang; tools/fuzz.sh)" OFF)
option(LAHAUT_FUZZ_ASAN "With LAHAUT_FUZZ: AddressSanitizer too (OFF: UBSan only, for long mesh runs)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
if(LAHAUT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LAHAUT_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Everything instrumented for coverage and checked; fuzz/ links libFuzzer's main into its targets.
  # Without ASan (LAHAUT_FUZZ_ASAN=OFF) the mesh targets run 10-100x faster: assimp's OBJ and PLY
  # readers allocate a 16 MiB and a 1 MiB buffer per file, which ASan maps fresh (and the kernel
  # zero-fills) every time; glibc reuses them. Findings are then replayed under ASan (ctest -L fuzz
  # in an ASan fuzz build, and the asan preset's mesh_fuzz_corpus_test).
  set(lahaut_fuzz_sanitizers undefined)
  if(LAHAUT_FUZZ_ASAN)
    set(lahaut_fuzz_sanitizers address,undefined)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,${lahaut_fuzz_sanitizers} -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${lahaut_fuzz_sanitizers})
  # toml++ header-only (not Debian's libtomlplusplus.so), so the TOML parser is instrumented too.
  add_library(lahaut_toml_header_only INTERFACE)
  target_compile_definitions(lahaut_toml_header_only INTERFACE TOML_HEADER_ONLY=1)
  # toml++ 3.3.0 (Debian's) reaches __builtin_unreachable in is_non_ascii_horizontal_whitespace for
  # code points U+00A1..U+0499 (upstream marzer/tomlplusplus#295, fixed by #305, not in Debian yet):
  # not checked in the files that include toml++, so the fuzzer goes on past it.
  target_compile_options(lahaut_toml_header_only INTERFACE -fno-sanitize=unreachable)
  add_library(tomlplusplus::tomlplusplus ALIAS lahaut_toml_header_only)
endif()

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
find_package(tomlplusplus QUIET)
if(NOT TARGET tomlplusplus::tomlplusplus)
  pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
  add_library(tomlplusplus::tomlplusplus ALIAS PkgConfig::TOMLPP)
endif()

# Project assets (scenes, meshes, textures, shaders) are found through this path at run time.
set(LAHAUT_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")

add_subdirectory(physics)
add_subdirectory(asset_io)  # meshes and images without GL (assimp, stb)
add_subdirectory(anim)
if(LAHAUT_GUI)
  add_subdirectory(render)
endif()
if(LAHAUT_APP)
  add_subdirectory(app)
endif()
if(LAHAUT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# After tests/ (enable_testing): the module's pytest suite is registered with ctest there.
if(LAHAUT_PYTHON AND LAHAUT_APP AND NOT LAHAUT_FUZZ)
  add_subdirectory(python)  # over app/sim's Simulation; needs lahaut_sim
endif()
if(LAHAUT_BENCH)
  add_subdirectory(bench)
endif()
if(LAHAUT_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()
