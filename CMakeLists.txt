cmake_minimum_required(VERSION 3.25)
project(ribbonmill VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(RIBBONMILL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(RIBBONMILL_TESTS "Build the tests" ON)
option(RIBBONMILL_BENCHMARKS "Build the Google Benchmark programs" ON)

# FMA contraction is the one value-changing transform GCC enables by default; keep it off so
# results do not depend on the compiler's instruction choice (Box2D does the same).
add_compile_options(-ffp-contract=off)
if(RIBBONMILL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Dependencies.cmake)

add_subdirectory(src)
add_subdirectory(scenes)
add_subdirectory(render)
add_subdirectory(tools)
if(RIBBONMILL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
