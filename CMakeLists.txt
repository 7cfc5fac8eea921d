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

add_compile_options(-Wall -Wextra)
if(TTSEP_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)

add_subdirectory(inner)
add_subdirectory(lcmtypes)
add_subdirectory(outer)
add_subdirectory(app)

if(TTSEP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(TTSEP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
