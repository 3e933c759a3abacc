# lahaut_anim: flock (boids), bird flap weights, exhaust particles and pipe wave. No GL.
file(GLOB ANIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(ANIM_SOURCES)
  add_library(lahaut_anim STATIC ${ANIM_SOURCES})
  set(scope PUBLIC)
else()
  add_library(lahaut_anim INTERFACE)
  set(scope INTERFACE)
endif()
target_include_directories(lahaut_anim ${scope} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(lahaut_anim ${scope} lahaut_physics_core)

# Big flocks step their birds in parallel (each bird's forces read only the step's start
# state, so the result does not depend on the thread count). Optional: serial without it.
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND AND ANIM_SOURCES)
  target_link_libraries(lahaut_anim PRIVATE OpenMP::OpenMP_CXX)
endif()
