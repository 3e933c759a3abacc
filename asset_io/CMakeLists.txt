# lahaut_assets: the GL-free asset library. Meshes through assimp (files, or bytes with a format
# hint), images through stb (decode, PNG write, procedural), the procedural fallback meshes, and
# where the generated assets live (LAHAUT_ASSET_DIR, $LAHAUT_ASSETS). No GL, no window, nothing
# of physics: the renderer uploads what it returns; headless code (an exporter) may read it.
find_package(assimp REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

file(GLOB ASSET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(lahaut_assets STATIC ${ASSET_SOURCES})
target_include_directories(lahaut_assets PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(lahaut_assets PRIVATE LAHAUT_ASSET_DIR="${LAHAUT_ASSET_DIR}")
target_link_libraries(lahaut_assets PUBLIC glm::glm PRIVATE assimp::assimp PkgConfig::STB)
