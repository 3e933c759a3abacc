# ctest script (tests/CMakeLists.txt): every #include of the project's own headers points down the
# layers docs/architecture.md draws, and the GL-free layers include no GL or window header.
#   physics   physics/ only (bullet/, custom/, scenes/, fidelity/)             asset_io  asset_io/ only
#   anim      anim/, physics/               render    render/, anim/, asset_io/, physics/
#   app/sim, app/export, app/commands (not gui/): no render/, sandbox/, commands/gui/ (they link no GL)
#   python    sim/, physics/, anim/ (the module links no GL); python/render also render/
# The fixed test below (a line this script must refuse) keeps the check from passing by matching nothing.
#   cmake -DSOURCE_DIR=path -P layers.cmake
set(kGlHeaders "#include *<(GL/|GLES|EGL/|epoxy/|GLFW/|imgui)")

set(failures "")
function(check_folder folder glob_root allowed_regex forbid_gl)
  file(GLOB_RECURSE files ${SOURCE_DIR}/${folder}/*.cpp ${SOURCE_DIR}/${folder}/*.hpp)
  if(NOT files)
    message(FATAL_ERROR "no sources under ${folder}/: the check would pass vacuously")
  endif()
  foreach(f ${files})
    if(glob_root AND f MATCHES "${glob_root}")
      continue()
    endif()
    file(STRINGS ${f} lines REGEX "^ *#include")
    foreach(line ${lines})
      if(forbid_gl AND line MATCHES "${kGlHeaders}")
        list(APPEND failures "${f}: ${line} (a GL-free layer)")
      endif()
      if(line MATCHES "#include *\"([a-z_]+)/" AND NOT CMAKE_MATCH_1 MATCHES "^(${allowed_regex})$")
        list(APPEND failures "${f}: ${line} (${folder}/ may include ${allowed_regex})")
      endif()
    endforeach()
  endforeach()
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

# Self-test: the matcher refuses what it must (a render/ file including app/).
if(NOT "#include \"app/sim/simulation.hpp\"" MATCHES "#include *\"([a-z_]+)/" OR NOT CMAKE_MATCH_1 STREQUAL "app")
  message(FATAL_ERROR "layers.cmake: the include pattern no longer matches a quoted include")
endif()
if(NOT "#include <epoxy/gl.h>" MATCHES "${kGlHeaders}")
  message(FATAL_ERROR "layers.cmake: the GL pattern no longer matches <epoxy/gl.h>")
endif()

check_folder(physics "" "physics|bullet|custom|scenes|fidelity" ON)  # its backends' subfolders
check_folder(asset_io "" "asset_io" ON)
check_folder(anim "" "anim|physics" ON)
check_folder(render "" "render|anim|asset_io|physics" OFF)
# The headless app: sim/ and commands/ outside commands/gui/ (app/ is on their include path, so
# "sim/..." and "commands/..." are theirs).
check_folder(app/sim "" "sim|physics|anim|asset_io" ON)
check_folder(app/export "" "export|sim|physics|anim|asset_io" ON)
check_folder(app/commands "/commands/gui/" "commands|export|sim|physics|anim|asset_io" ON)
# The Python module (python/, but render/): over app/sim, GL-free; python/render (the optional
# _lahaut_render) draws.
check_folder(python "/python/render/" "sim|physics|anim" ON)
check_folder(python/render "" "render|sim|physics|anim" OFF)

if(failures)
  string(REPLACE ";" "\n" text "${failures}")
  message(FATAL_ERROR "includes that point up or pull GL into a GL-free layer:\n${text}")
endif()
message(STATUS "every include points down the layers")
