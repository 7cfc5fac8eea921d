add_executable(bench_inner bench_inner.cpp)
target_link_libraries(bench_inner PRIVATE ttsep_inner benchmark::benchmark)
