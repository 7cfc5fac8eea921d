add_library(ttsep_inner
  train.cpp
  track.cpp
  time_windows.cpp
  phase_integrals.cpp
  strategy.cpp
  block_trajectory.cpp
  block_shapes.cpp
  block_model.cpp
  newton.cpp
  banded_lu.cpp
  dense_lu.cpp
  pinned_chain.cpp
  single_journey.cpp
  pin_operations.cpp
  active_set.cpp
  forced_run.cpp
  two_sided_windows.cpp
  single_train_solver.cpp
  fastest_run.cpp
  graded_journey.cpp
  speed_profile.cpp
)
target_include_directories(ttsep_inner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ttsep_inner PUBLIC Eigen3::Eigen PRIVATE Boost::boost)
