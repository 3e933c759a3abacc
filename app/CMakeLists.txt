# The `lahaut` command. Its headless part (sim/, commands/) needs no display; the sandbox
# and the render command are added when LAHAUT_GUI is on.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
add_library(lahaut_sim STATIC ${SIM_SOURCES})
target_include_directories(lahaut_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lahaut_sim PUBLIC lahaut_physics lahaut_anim nlohmann_json::nlohmann_json)

file(GLOB COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(lahaut main.cpp ${COMMAND_SOURCES})
target_link_libraries(lahaut PRIVATE lahaut_sim CLI11::CLI11 Threads::Threads)

if(LAHAUT_GUI)
  file(GLOB SANDBOX_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/*.cpp)
  if(SANDBOX_SOURCES)
    target_sources(lahaut PRIVATE ${SANDBOX_SOURCES})
  endif()
  file(GLOB GUI_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/gui/*.cpp)
  target_sources(lahaut PRIVATE ${GUI_COMMAND_SOURCES})
  target_link_libraries(lahaut PRIVATE lahaut_render)
  target_compile_definitions(lahaut PRIVATE LAHAUT_WITH_GUI=1)
endif()
