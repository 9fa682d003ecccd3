find_package(GTest REQUIRED)
include(GoogleTest)

add_library(spindle_test_support STATIC support/test_models.cpp support/hybrid_models.cpp support/module_chains.cpp)
target_include_directories(spindle_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(spindle_test_support PUBLIC spindle GTest::gtest)
target_compile_definitions(spindle_test_support PUBLIC SPINDLE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
                                                       SPINDLE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

find_package(Threads REQUIRED)

function(spindle_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE spindle_test_support GTest::gtest_main Threads::Threads)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120)
endfunction()

# One executable per directory of test sources.
foreach(suite spatial io algorithms submechanisms hybrid analysis threads)
  file(GLOB suite_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/*.cpp)
  if(suite_sources)
    spindle_test(test_${suite} ${suite_sources})
  endif()
endforeach()

# Allocation counting replaces the global operator new, so it gets its own executable.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/alloc/test_no_allocation.cpp)
  spindle_test(test_no_allocation alloc/test_no_allocation.cpp)
endif()

if(SPINDLE_WITH_MUJOCO AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mujoco/CMakeLists.txt)
  add_subdirectory(mujoco)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
