# lahaut_physics: the scene description and both solvers. No GL, no GLFW, no ImGui.
# Split in three so each part builds and is tested on its own:
#   lahaut_physics_core  scene spec, TOML loading, scene builders, forces, shared layout
#   lahaut_custom        the hand-written solver
#   lahaut_bullet        Bullet Physics
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.cpp)
list(FILTER CORE_SOURCES EXCLUDE REGEX "backend_factory\\.cpp$")
add_library(lahaut_physics_core STATIC ${CORE_SOURCES})
target_include_directories(lahaut_physics_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR})
target_link_libraries(lahaut_physics_core PUBLIC glm::glm tomlplusplus::tomlplusplus)
target_compile_definitions(lahaut_physics_core PUBLIC LAHAUT_ASSET_DIR="${LAHAUT_ASSET_DIR}")
# The built-in canopy shapes keep their OBJs' bytes (tests/app/canopy_cli_test.cpp): no fused
# multiply-adds (GCC contracts a * b + c where the target has them), one rounding per operation.
set_source_files_properties(canopy_builtin_shapes.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

file(GLOB CUSTOM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/custom/*.cpp)
add_library(lahaut_custom STATIC ${CUSTOM_SOURCES})
target_link_libraries(lahaut_custom PUBLIC lahaut_physics_core)

file(GLOB BULLET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bullet/*.cpp)
add_library(lahaut_bullet STATIC ${BULLET_SOURCES})
target_link_libraries(lahaut_bullet PUBLIC lahaut_physics_core PkgConfig::BULLET)

# The fidelity cases (fidelity/): small scenes against closed forms, run on any backend by name,
# so they sit above both solvers, beside the factory.
file(GLOB FIDELITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fidelity/*.cpp)
add_library(lahaut_physics STATIC backend_factory.cpp ${FIDELITY_SOURCES})
target_link_libraries(lahaut_physics PUBLIC lahaut_custom lahaut_bullet)
