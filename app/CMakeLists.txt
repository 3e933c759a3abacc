# The `lahaut` command. Its headless part (sim/, commands/) needs no display and links no GL; the
# sandbox and the render/run commands (commands/gui/) are added when LAHAUT_GUI is on.
#   lahaut_export    the glTF exporter (export/), GL-free
#   lahaut_commands  step, bench, compare, export (compiled once, shared by both executables below)
#   lahaut_headless  main.cpp without LAHAUT_WITH_GUI: what `-DLAHAUT_GUI=OFF` builds as `lahaut`,
#                    built in every configuration so a test can check it links no GL (ldd)
#   lahaut           the command users run (with the GUI when LAHAUT_GUI is on)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
add_library(lahaut_sim STATIC ${SIM_SOURCES})
target_include_directories(lahaut_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# lahaut_assets: the meshes a scene names that shape its physics (scene_files.hpp), read here.
target_link_libraries(lahaut_sim PUBLIC lahaut_physics lahaut_anim lahaut_assets nlohmann_json::nlohmann_json)

# lahaut_export: the baked glTF 2.0 flight (export/), GL-free: a Simulation's snapshots and
# lahaut_assets' meshes written with Debian's tinygltf (libtinygltf-dev).
find_package(TinyGLTF REQUIRED)
file(GLOB EXPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/export/*.cpp)
add_library(lahaut_export STATIC ${EXPORT_SOURCES})
target_link_libraries(lahaut_export PUBLIC lahaut_sim lahaut_assets TinyGLTF::TinyGLTF)
target_compile_definitions(lahaut_export PUBLIC LAHAUT_VERSION="${PROJECT_VERSION}")  # into asset.extras

file(GLOB COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_library(lahaut_commands STATIC ${COMMAND_SOURCES})
# lahaut_assets: meshes and images without GL, for the headless commands (an exporter) to read.
target_link_libraries(lahaut_commands PUBLIC lahaut_sim lahaut_export lahaut_assets CLI11::CLI11 Threads::Threads)

add_executable(lahaut_headless main.cpp)
target_link_libraries(lahaut_headless PRIVATE lahaut_commands)

add_executable(lahaut main.cpp)
target_link_libraries(lahaut PRIVATE lahaut_commands)

if(LAHAUT_GUI)
  # Dear ImGui comes from Debian's libimgui-dev (imgui.pc + libimgui.a); its GLFW and OpenGL 3
  # backends are compiled here from the package's examples, the GL backend on libepoxy (the
  # renderer's loader) instead of its own gl3w: IMGUI_IMPL_OPENGL_LOADER_CUSTOM with
  # <epoxy/gl.h> included ahead of the backend's source.
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
  pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
  find_package(glfw3 REQUIRED)
  set(IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends CACHE PATH
      "where libimgui-dev ships imgui_impl_glfw.cpp and imgui_impl_opengl3.cpp")
  add_library(lahaut_imgui_backends STATIC ${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
                                           ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
  target_include_directories(lahaut_imgui_backends SYSTEM PUBLIC /usr/include/imgui /usr/include/imgui/backends)
  target_compile_definitions(lahaut_imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
  target_compile_options(lahaut_imgui_backends PRIVATE -include epoxy/gl.h -w)
  target_link_libraries(lahaut_imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::EPOXY glfw)

  file(GLOB SANDBOX_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/*.cpp)
  if(SANDBOX_SOURCES)
    target_sources(lahaut PRIVATE ${SANDBOX_SOURCES})
  endif()
  target_link_libraries(lahaut PRIVATE lahaut_imgui_backends PkgConfig::STB)
  file(GLOB GUI_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/gui/*.cpp)
  target_sources(lahaut PRIVATE ${GUI_COMMAND_SOURCES})
  target_link_libraries(lahaut PRIVATE lahaut_render)
  target_compile_definitions(lahaut PRIVATE LAHAUT_WITH_GUI=1)
endif()
