# Native libFuzzer targets over the C++ core (scripts/fuzz.sh configures this with clang):
# the core's sources are compiled again with the fuzzer's coverage instrumentation and
# AddressSanitizer + UndefinedBehaviorSanitizer, one library per module as in wasm/CMakeLists.txt.
cmake_minimum_required(VERSION 3.16)
project(cagedeform_fuzz CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "libFuzzer targets need clang (CMAKE_CXX_COMPILER=clang++-14)")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

set(CORE ${CMAKE_CURRENT_SOURCE_DIR}/../../wasm/src)
set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(-O1 -g ${SANITIZE})

file(GLOB COMMON_SOURCES CONFIGURE_DEPENDS ${CORE}/common/*.cpp)
file(GLOB MVC_SOURCES CONFIGURE_DEPENDS ${CORE}/mvc/*.cpp)
file(GLOB CAGE_SOURCES CONFIGURE_DEPENDS ${CORE}/cage/*.cpp)
file(GLOB GREEN_SOURCES CONFIGURE_DEPENDS ${CORE}/green/*.cpp)
foreach(module common mvc cage green)
  string(TOUPPER ${module} upper)
  add_library(fz_${module} STATIC ${${upper}_SOURCES})
  target_include_directories(fz_${module} PUBLIC ${CORE})
  target_link_libraries(fz_${module} PUBLIC Eigen3::Eigen)
  target_compile_options(fz_${module} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()
target_link_libraries(fz_mvc PUBLIC fz_common)
target_link_libraries(fz_cage PUBLIC fz_common)
target_link_libraries(fz_green PUBLIC fz_mvc)

foreach(target mvc green cage topology)
  add_executable(${target}_fuzz ${target}_fuzz.cpp)
  target_compile_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer ${SANITIZE})
endforeach()
target_link_libraries(mvc_fuzz PRIVATE fz_mvc)
# green_fuzz measures distances to the cage with the cage module's point-triangle distance.
target_link_libraries(green_fuzz PRIVATE fz_green fz_cage)
target_link_libraries(cage_fuzz PRIVATE fz_cage)
target_link_libraries(topology_fuzz PRIVATE fz_common)
