add_executable(bench_inner bench_inner.cpp)
target_link_libraries(bench_inner PRIVATE ttsep_inner benchmark::benchmark)

# The outer benchmark (scripts/bench-outer.sh) and the generator of its scenarios.
add_executable(make_scenarios make_scenarios.cpp)
target_link_libraries(make_scenarios PRIVATE ttsep_app)
