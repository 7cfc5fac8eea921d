add_executable(bench_inner bench_inner.cpp)
target_link_libraries(bench_inner PRIVATE ttsep_inner benchmark::benchmark)
# Its cases as a plain loop, for instruction counts (valgrind --tool=callgrind).
add_executable(inner_driver inner_driver.cpp)
target_link_libraries(inner_driver PRIVATE ttsep_inner)

# The outer benchmark (scripts/bench-outer.sh) and the generator of its scenarios.
add_executable(make_scenarios make_scenarios.cpp)
target_link_libraries(make_scenarios PRIVATE ttsep_app)
find_package(CLI11 CONFIG QUIET)
find_package(nlohmann_json 3.2 REQUIRED)
add_executable(bench_outer bench_outer.cpp)
target_link_libraries(bench_outer PRIVATE ttsep_app ttsep_outer nlohmann_json::nlohmann_json)
if(TARGET CLI11::CLI11)
  target_link_libraries(bench_outer PRIVATE CLI11::CLI11)
else()
  find_path(TTSEP_BENCH_CLI11_INCLUDE_DIR NAMES CLI/CLI.hpp REQUIRED)
  target_include_directories(bench_outer PRIVATE ${TTSEP_BENCH_CLI11_INCLUDE_DIR})
endif()

# The reference solver on fleets made from a two-train scenario (bench/reference_fleet.cpp).
if(TARGET ttsep_reference)
  add_executable(reference_fleet reference_fleet.cpp)
  target_link_libraries(reference_fleet PRIVATE ttsep_app ttsep_reference nlohmann_json::nlohmann_json)
endif()

# The single-train acceptance cases of issue 14 on real lines, exact solver against the
# reference at two meshes (scripts/bench-real-lines.sh, results/bench/real-lines.md).
if(TARGET ttsep_reference)
  add_executable(bench_real_lines bench_real_lines.cpp)
  target_link_libraries(bench_real_lines PRIVATE ttsep_app ttsep_reference nlohmann_json::nlohmann_json)
endif()
