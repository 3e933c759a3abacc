# ctest script (tests/CMakeLists.txt): `ldd HEADLESS` lists none of libGL, libEGL, libGLX, libOpenGL,
# libepoxy, libglfw (nor X11), so `lahaut step`, `bench` and `compare` built with -DLAHAUT_GUI=OFF
# run where no GL is installed. Not vacuous: ldd's answer must name libc (it was read), and when
# GUI is given (the GUI build's `lahaut`), the same pattern must find epoxy in it.
#   cmake -DHEADLESS=path [-DGUI=path] -P links_no_gl.cmake
set(kGlLibraries "lib(GL|EGL|GLX|OpenGL|GLdispatch|epoxy|glfw|X11)\\.so")

function(ldd_of exe out)
  execute_process(COMMAND ldd ${exe} OUTPUT_VARIABLE text ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ldd ${exe} failed (${rc}): ${err}")
  endif()
  if(NOT text MATCHES "libc\\.so")
    message(FATAL_ERROR "ldd ${exe} does not list libc: not a dynamic executable?\n${text}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

ldd_of(${HEADLESS} headless)
string(REGEX MATCHALL "[^\n]*${kGlLibraries}[^\n]*" found "${headless}")
if(found)
  message(FATAL_ERROR "${HEADLESS} links GL or windowing libraries:\n${found}")
endif()
message(STATUS "${HEADLESS}: no GL, EGL, epoxy, GLFW or X11 among its libraries")

if(GUI)
  ldd_of(${GUI} gui)
  if(NOT gui MATCHES "libepoxy\\.so")
    message(FATAL_ERROR "${GUI} (the GUI build) lists no libepoxy: the pattern would miss GL")
  endif()
  message(STATUS "${GUI}: links libepoxy, as a GUI build must (the check can see it)")
endif()
