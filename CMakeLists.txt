cmake_minimum_required(VERSION 3.22)
project(spindle VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPINDLE_BUILD_TESTS "Build the unit tests" ON)
option(SPINDLE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SPINDLE_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
option(SPINDLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPINDLE_WITH_MUJOCO "Compare against MuJoCo in the tests (needs libmujoco-dev)" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
find_package(CLI11 QUIET)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SPINDLE_NATIVE)
  add_compile_options(-march=native)
endif()
if(SPINDLE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(spindle
  src/error.cpp
  src/spatial/se3.cpp
  src/spatial/inertia.cpp
  src/model/model.cpp
  src/model/data.cpp
  src/io/urdf.cpp
  src/algorithms/configuration.cpp
  src/algorithms/kinematics.cpp
  src/algorithms/jacobian.cpp
  src/algorithms/rnea.cpp
  src/algorithms/crba.cpp
  src/algorithms/aba.cpp
  src/algorithms/center_of_mass.cpp
  src/algorithms/energy.cpp
)
target_include_directories(spindle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(spindle PUBLIC Eigen3::Eigen PRIVATE ${urdfdom_LIBRARIES} PkgConfig::TINYXML)
target_include_directories(spindle PRIVATE ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(spindle PUBLIC SPINDLE_VERSION="${PROJECT_VERSION}")

add_subdirectory(apps)

if(SPINDLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPINDLE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
