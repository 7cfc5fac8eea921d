# The reference solver: the whole k-train problem (two trains: k = 2) as one NLP, solved by
# IPOPT. Independent of inner/ and outer/ by design (it checks them). Only added when IPOPT is
# found (top level).
add_library(ttsep_reference
  reference_problem.cpp
  transcription.cpp
  ipopt_transcription.cpp
)
target_include_directories(ttsep_reference PUBLIC ${PROJECT_SOURCE_DIR})
# IPOPT 3.11.9 has no CMake package; its pkg-config file carries the needed -DHAVE_CSTDDEF.
target_link_libraries(ttsep_reference PRIVATE PkgConfig::IPOPT)
