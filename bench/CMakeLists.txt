# rigidbatch_bench: Google Benchmark rows for every operation (see bench/main.cpp).
add_executable(rigidbatch_bench
  main.cpp
  stream_bench.cpp
  so3_bench.cpp
  support/harness.cpp
  support/summary_reporter.cpp)
target_include_directories(rigidbatch_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rigidbatch_bench PRIVATE rigidbatch Eigen3::Eigen benchmark::benchmark
  rigidbatch_warnings)
