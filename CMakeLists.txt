cmake_minimum_required(VERSION 3.20)
project(ttsep VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TTSEP_WERROR "Treat warnings as errors (on in CI)" OFF)
option(TTSEP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TTSEP_BUILD_BENCH "Build the Google Benchmark programs" ON)

# The model's structs (Track, Train, ...) are aggregates whose every member has a default, so an
# initializer that names only the leading members is complete: the warning would be noise.
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)
if(TTSEP_WERROR)
  add_compile_options(-Werror)
endif()

# `cmake --install build --prefix P` puts ttsep and the lcm-spy launcher in P/bin and the LCM
# types jar in P/share/java (install rules in app/ and lcmtypes/).
include(GNUInstallDirs)

# Sanitizer builds (.ci/run): "address,undefined" or "thread"; empty for none. Undefined
# behaviour aborts the test instead of printing and going on.
set(TTSEP_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), e.g. address,undefined or thread")
if(TTSEP_SANITIZE)
  add_compile_options(-fsanitize=${TTSEP_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${TTSEP_SANITIZE})
  if(TTSEP_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
  # GCC 12's -Wmaybe-uninitialized misfires on libstdc++'s own <regex> once ASan instruments it
  # (std::function inside _StateT, the same code is clean in the normal build). It stays a
  # warning here; only the instrumented build stops treating it as an error.
  add_compile_options(-Wno-error=maybe-uninitialized)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)

add_subdirectory(inner)
add_subdirectory(lcmtypes)
add_subdirectory(outer)

# --- reference solver (reference/): only with IPOPT (coinor-libipopt-dev, found by pkg-config) ---
option(TTSEP_WITH_IPOPT "Build the IPOPT reference solver when IPOPT is found" ON)
set(TTSEP_HAVE_IPOPT OFF)
if(TTSEP_WITH_IPOPT)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
  endif()
  if(IPOPT_FOUND)
    set(TTSEP_HAVE_IPOPT ON)
    message(STATUS "IPOPT ${IPOPT_VERSION} found: building the reference solver (ttsep reference)")
    add_subdirectory(reference)
  else()
    message(STATUS "IPOPT not found (pkg-config ipopt): building without the reference solver")
  endif()
endif()

add_subdirectory(app)
add_subdirectory(tools)

if(TTSEP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(TTSEP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
