# lahaut_render: OpenGL 3.3 core drawing of a WorldSnapshot (house, instanced balloons, strings,
# curtains, pipes, ground, sky, sun shadows) into a window or an offscreen multisampled FBO.
# Reads snapshot types only; owns no physics. Shaders live in assets/shaders. Meshes and images
# come decoded from lahaut_assets (asset_io/): this library only uploads and draws them.
find_package(glfw3 REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(lahaut_render STATIC ${RENDER_SOURCES})
target_include_directories(lahaut_render PUBLIC ${CMAKE_SOURCE_DIR})
# lahaut_physics_core brings the snapshot/scene headers and LAHAUT_ASSET_DIR; nothing of the solvers.
target_link_libraries(lahaut_render PUBLIC lahaut_physics_core lahaut_assets PkgConfig::EPOXY glfw)
