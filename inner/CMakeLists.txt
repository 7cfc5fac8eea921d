add_library(ttsep_inner
  train.cpp
  track.cpp
  time_windows.cpp
  phase_integrals.cpp
  strategy.cpp
  block_model.cpp
  single_train_solver.cpp
  fastest_run.cpp
  speed_profile.cpp
)
target_include_directories(ttsep_inner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ttsep_inner PUBLIC Eigen3::Eigen PRIVATE Boost::boost)
