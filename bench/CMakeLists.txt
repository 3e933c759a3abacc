# Google Benchmark microbenchmarks of the hot kernels.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(bench_sources)
  add_executable(lahaut_microbench ${bench_sources})
  target_link_libraries(lahaut_microbench PRIVATE lahaut_physics lahaut_anim benchmark::benchmark_main)
endif()
