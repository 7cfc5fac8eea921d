# The outer search (docs/theory.md §4): SeparationProblem, OuterSearch over NLopt, progress
# sinks. NLopt appears only in nlopt_strategies.cpp, LCM only in lcm_progress_sink.cpp.
find_package(NLopt REQUIRED)
find_package(Threads REQUIRED)

add_library(ttsep_outer
  timetable.cpp
  separation_problem.cpp
  certificate.cpp
  outer_search.cpp
  algorithm_registry.cpp
  nlopt_strategies.cpp
  coordinate_search.cpp
  terminal_progress_sink.cpp
)
target_include_directories(ttsep_outer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ttsep_outer PUBLIC ttsep_inner Threads::Threads PRIVATE NLopt::nlopt)

if(TTSEP_HAVE_LCM)
  target_sources(ttsep_outer PRIVATE lcm_progress_sink.cpp)
  target_link_libraries(ttsep_outer PRIVATE ttsep_lcmtypes)
  target_compile_definitions(ttsep_outer PUBLIC TTSEP_HAVE_LCM=1)
endif()
