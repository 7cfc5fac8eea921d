# The application layer: scenario files, output formats and the `ttsep` command line.
# ttsep_app holds everything but main() so that the tests can link it.

# --- toml++ (Debian 12: compiled libtomlplusplus 3.3 with a CMake config; other installs may be
# header-only or pkg-config only) ---
find_package(tomlplusplus CONFIG QUIET)
if(TARGET tomlplusplus::tomlplusplus)
  set(TTSEP_TOML_TARGET tomlplusplus::tomlplusplus)
else()
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(TTSEP_TOMLPP QUIET IMPORTED_TARGET tomlplusplus)
  endif()
  if(TTSEP_TOMLPP_FOUND)
    set(TTSEP_TOML_TARGET PkgConfig::TTSEP_TOMLPP)
  else()
    find_path(TTSEP_TOMLPP_INCLUDE_DIR NAMES toml++/toml.hpp toml++/toml.h)
    if(NOT TTSEP_TOMLPP_INCLUDE_DIR)
      message(FATAL_ERROR "toml++ not found: install libtomlplusplus-dev (scripts/install-deps.sh)")
    endif()
    add_library(ttsep_tomlplusplus INTERFACE)
    target_include_directories(ttsep_tomlplusplus INTERFACE ${TTSEP_TOMLPP_INCLUDE_DIR})
    target_compile_definitions(ttsep_tomlplusplus INTERFACE TOML_HEADER_ONLY=1)
    set(TTSEP_TOML_TARGET ttsep_tomlplusplus)
  endif()
endif()

# --- CLI11 (header-only) ---
find_package(CLI11 CONFIG QUIET)
if(TARGET CLI11::CLI11)
  set(TTSEP_CLI11_TARGET CLI11::CLI11)
else()
  find_path(TTSEP_CLI11_INCLUDE_DIR NAMES CLI/CLI.hpp)
  if(NOT TTSEP_CLI11_INCLUDE_DIR)
    message(FATAL_ERROR "CLI11 not found: install libcli11-dev (scripts/install-deps.sh)")
  endif()
  add_library(ttsep_cli11 INTERFACE)
  target_include_directories(ttsep_cli11 INTERFACE ${TTSEP_CLI11_INCLUDE_DIR})
  set(TTSEP_CLI11_TARGET ttsep_cli11)
endif()

# --- nlohmann/json (header-only) ---
find_package(nlohmann_json 3.2 REQUIRED)

add_library(ttsep_app
  scenario.cpp
  train_input.cpp
  import_command.cpp
  toml_input.cpp
  output.cpp
  commands.cpp
  optimize_command.cpp
  reference_command.cpp
  campaign_spec.cpp
  campaign_runner.cpp
  campaign_output.cpp
  output_lock.cpp
  plots.cpp
  campaign_command.cpp
)
target_include_directories(ttsep_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ttsep_app
  PUBLIC ttsep_inner ttsep_outer nlohmann_json::nlohmann_json
  PRIVATE ${TTSEP_TOML_TARGET})

if(TTSEP_HAVE_IPOPT)
  target_link_libraries(ttsep_app PUBLIC ttsep_reference)
  target_compile_definitions(ttsep_app PUBLIC TTSEP_HAVE_IPOPT)
endif()
# Campaign status over LCM: the adapter is the only app file that includes LCM.
if(TTSEP_HAVE_LCM)
  target_sources(ttsep_app PRIVATE campaign_lcm_observer.cpp)
  target_link_libraries(ttsep_app PRIVATE ttsep_lcmtypes)
endif()

add_executable(ttsep main.cpp)
target_link_libraries(ttsep PRIVATE ttsep_app ${TTSEP_CLI11_TARGET})
# `ttsep --version`: the one version number is project(VERSION) in the top CMakeLists.txt.
target_compile_definitions(ttsep PRIVATE TTSEP_VERSION="${PROJECT_VERSION}")
install(TARGETS ttsep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
