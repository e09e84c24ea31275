cmake_minimum_required(VERSION 3.25)
project(forcecell VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(FORCECELL_BUILD_TESTS "Build unit and integration tests" ON)
option(FORCECELL_BUILD_BENCH "Build Google Benchmark programs" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)
find_package(mujoco REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Qt6 REQUIRED COMPONENTS Core Gui)

# Warnings are errors on our own targets only (not on third-party headers).
function(fc_target_defaults target)
  # -Wno-restrict: GCC 12 false positive inside libstdc++ string code at -O3 (GCC PR 105651).
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-restrict)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

set(FORCECELL_RESOURCE_DIR "${PROJECT_SOURCE_DIR}/resources")
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/forcecell/version.h @ONLY)

add_subdirectory(station)
add_subdirectory(backend)
add_subdirectory(app)

if(FORCECELL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
