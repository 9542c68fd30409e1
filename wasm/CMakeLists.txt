# Native build of the same C++ core that wasm/build.sh compiles to WebAssembly:
# fast GoogleTest unit tests (ctest) and native benchmark binaries.
cmake_minimum_required(VERSION 3.16)
project(cagedeform_core CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3")
option(CAGEDEFORM_NATIVE_ARCH "Tune the optimized build for this CPU (benchmarks)" OFF)
if(CAGEDEFORM_NATIVE_ARCH)
  add_compile_options(-march=native)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# One library per module folder, so each can be built and tested on its own.
file(GLOB COMMON_SOURCES CONFIGURE_DEPENDS src/common/*.cpp)
file(GLOB MVC_SOURCES CONFIGURE_DEPENDS src/mvc/*.cpp)
file(GLOB CAGE_SOURCES CONFIGURE_DEPENDS src/cage/*.cpp)
file(GLOB GREEN_SOURCES CONFIGURE_DEPENDS src/green/*.cpp)

add_library(cd_common STATIC ${COMMON_SOURCES} src/common/status.h)
target_include_directories(cd_common PUBLIC src)
target_link_libraries(cd_common PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_options(cd_common PRIVATE -Wall -Wextra)

add_library(cd_mvc STATIC ${MVC_SOURCES})
target_link_libraries(cd_mvc PUBLIC cd_common)
target_compile_options(cd_mvc PRIVATE -Wall -Wextra)

# Green coordinates reuse the MVC argument checks, degenerate-triangle rule and SIMD layer.
add_library(cd_green STATIC ${GREEN_SOURCES})
target_link_libraries(cd_green PUBLIC cd_mvc)
target_compile_options(cd_green PRIVATE -Wall -Wextra)

add_library(cd_cage STATIC ${CAGE_SOURCES})
target_link_libraries(cd_cage PUBLIC cd_common)
target_compile_options(cd_cage PRIVATE -Wall -Wextra)

# Tests mirror the source tree: tests/native/<module>/*.cpp -> test_<module>.
enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)
set(CD_FIXTURES "${CMAKE_CURRENT_SOURCE_DIR}/../tests/fixtures")
set(CD_SHARED_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../../shared/data")
foreach(module common mvc green cage)
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../tests/native/${module}/*.cpp)
  if(TEST_SOURCES)
    add_executable(test_${module} ${TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/../tests/native/test_support.cpp)
    target_include_directories(test_${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../tests/native)
    target_link_libraries(test_${module} PRIVATE cd_green cd_mvc cd_cage cd_common GTest::gtest_main)
    target_compile_definitions(test_${module} PRIVATE
      CD_FIXTURES="${CD_FIXTURES}" CD_SHARED_DATA="${CD_SHARED_DATA}")
    gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# Benchmark drivers (bench/native/*.cpp), one executable each.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../bench/native/*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/../tests/native/test_support.cpp)
  target_include_directories(bench_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../tests/native)
  target_link_libraries(bench_${name} PRIVATE cd_green cd_mvc cd_cage cd_common)
  target_compile_definitions(bench_${name} PRIVATE
    CD_FIXTURES="${CD_FIXTURES}" CD_SHARED_DATA="${CD_SHARED_DATA}")
endforeach()
