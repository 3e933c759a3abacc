# Tests of the lahaut command as a user runs it: real processes, real exit codes, real output.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${test_sources})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  # lahaut_anim: the sandbox headers tested here include the animation layer's spec.
  # lahaut_sim: the Simulation driven directly (the soak, saving and restoring its state).
  target_link_libraries(${stem} PRIVATE lahaut_sim lahaut_physics lahaut_anim GTest::gtest_main)
  target_include_directories(${stem} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${stem} PRIVATE LAHAUT_EXE="$<TARGET_FILE:lahaut>"
                                            LAHAUT_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
  if(LAHAUT_GUI)  # `lahaut` has the GUI's subcommands (render, run) too
    target_compile_definitions(${stem} PRIVATE LAHAUT_WITH_GUI=1)
  endif()
  add_dependencies(${stem} lahaut)
  # The sandbox's logic on the real simulation: its sources that include no ImGui, GLFW or GL
  # (actions, typed slider values, ...), compiled in.
  if(stem MATCHES "^sandbox_robustness")
    file(GLOB sandbox_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/sandbox/*.cpp)
    foreach(f ${sandbox_sources})
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${f})  # re-read when it changes
      file(READ ${f} text)
      if(NOT text MATCHES "#include [<\"](imgui|GLFW|epoxy)")
        target_sources(${stem} PRIVATE ${f})
      endif()
    endforeach()
    target_link_libraries(${stem} PRIVATE lahaut_sim lahaut_commands)  # export_job: the exporter, PendingStream
    if(TARGET lahaut_render)
      target_link_libraries(${stem} PRIVATE lahaut_render)
    endif()
  endif()
  if(stem MATCHES "^sandbox_export")  # the Export section's job alone: no GL, no ImGui, any build
    target_sources(${stem} PRIVATE ${CMAKE_SOURCE_DIR}/app/sandbox/export_job.cpp)
    target_link_libraries(${stem} PRIVATE lahaut_commands)
  endif()
  # The canopy's mesh loaded as the commands load it (load_canopy_mesh): the canopy tests, and
  # sandbox_checkpoint and sim_swap, which compile the sandbox's actions.cpp (its scene load) in; the house
  # mesh's fit (app/sim/house_mesh_fit), called directly.
  if(stem MATCHES "^canopy|^sandbox_checkpoint|^sim_swap|^house_mesh")
    target_link_libraries(${stem} PRIVATE lahaut_commands)
  endif()
  if(stem MATCHES "^sandbox_gui")  # opens the sandbox's window under Xvfb
    gtest_discover_tests(${stem} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app ENVIRONMENT "${LAHAUT_GL_TEST_ENV}")
  else()
    gtest_discover_tests(${stem} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app)
  endif()
endforeach()

# The balloon-count sweep (docs/robustness.md): every registered scene on both backends at 1, 10,
# 100 and 1,000 balloons, each run sound within the accuracy bounds, reported diverged or refused,
# and the backends' house altitudes within 5% where both fly. Under the sanitizers (about ten times
# slower) the 1,000s are left to the release suite. Debian's python3 (the setup's), no shell.
set(sweep_counts 1,10,100,1000)
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  set(sweep_counts 1,10,100)
endif()
add_test(NAME count_sweep COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/count_sweep.py
                                  --lahaut $<TARGET_FILE:lahaut> --counts ${sweep_counts} --seconds 3 --jobs 1)
set_tests_properties(count_sweep PROPERTIES LABELS app TIMEOUT 900)
