cmake_minimum_required(VERSION 3.22)
project(raekit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Sanitizer builds (CMakePresets.json: "sanitize" = ASan + UBSan, "tsan" = ThreadSanitizer;
# scripts/setup --sanitize). Everything of ours is instrumented; Debian's libraries are not.
set(RAEKIT_SANITIZE "" CACHE STRING "Sanitizers for every target: address,undefined or thread")
if(RAEKIT_SANITIZE)
  add_compile_options(-fsanitize=${RAEKIT_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${RAEKIT_SANITIZE})
endif()

# libFuzzer targets (fuzz/, scripts/fuzz): clang only. The libraries get coverage
# instrumentation (fuzzer-no-link) and ASan + UBSan; the fuzz_* executables link libFuzzer.
option(RAEKIT_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(RAEKIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RAEKIT_FUZZ needs clang (cmake --preset fuzz, or -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the read-only ARIAC trial files live (tests read them in place, never copied).
# Default: ../shared/ariac beside the checkout, else the workplace's /work/shared/ariac.
set(_ariac "${CMAKE_SOURCE_DIR}/../shared/ariac")
if(NOT EXISTS "${_ariac}/ariac2019_final_01.yaml" AND EXISTS "/work/shared/ariac/ariac2019_final_01.yaml")
  set(_ariac "/work/shared/ariac")
endif()
set(RAEKIT_ARIAC_DIR "${_ariac}" CACHE PATH "ARIAC trial YAML directory")
if(NOT EXISTS "${RAEKIT_ARIAC_DIR}/ariac2019_final_01.yaml")
  message(WARNING "ARIAC trial files not found in ${RAEKIT_ARIAC_DIR}: tests that read them will fail")
endif()

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
find_package(PNG REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_package(ompl REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)

# OMPL's config has no imported target: wrap it.
add_library(raekit_ompl INTERFACE)
target_include_directories(raekit_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(raekit_ompl INTERFACE ${OMPL_LIBRARIES})

add_library(raekit_osmesa INTERFACE)
target_link_libraries(raekit_osmesa INTERFACE ${OSMESA_LIBRARY})

# One static library per module: src/<m>/**.cpp (a module may group its sources in folders, as
# domain's methods/) with headers in include/raekit/<m>/.
function(raekit_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  if(srcs)
    set(kind PUBLIC)
    add_library(raekit_${name} STATIC ${srcs})
  else()  # a module with headers only (or not written yet)
    set(kind INTERFACE)
    add_library(raekit_${name} INTERFACE)
  endif()
  target_include_directories(raekit_${name} ${kind} ${CMAKE_SOURCE_DIR}/include)
  target_link_libraries(raekit_${name} ${kind} ${M_DEPS})
  target_compile_definitions(raekit_${name} ${kind}
    RAEKIT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" RAEKIT_VERSION="${PROJECT_VERSION}")
endfunction()

# One GoogleTest binary per module: tests/<m>/*.cpp. Suites named *Slow* are labelled "slow".
include(GoogleTest)
enable_testing()
function(raekit_tests name)
  cmake_parse_arguments(T "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/${name}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(test_${name} ${srcs})
  target_link_libraries(test_${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(test_${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(test_${name} PRIVATE
    RAEKIT_ARIAC_DIR="${RAEKIT_ARIAC_DIR}" RAEKIT_BINARY="$<TARGET_FILE:raekit>")
  gtest_discover_tests(test_${name} TEST_FILTER "-*Slow*" PROPERTIES LABELS unit
    DISCOVERY_TIMEOUT 60 TEST_PREFIX "${name}.")
  gtest_discover_tests(test_${name} TEST_FILTER "*Slow*" PROPERTIES LABELS slow
    DISCOVERY_TIMEOUT 60 TEST_PREFIX "${name}.")
endfunction()

raekit_module(common DEPS fmt::fmt Eigen3::Eigen nlohmann_json::nlohmann_json)
raekit_module(orders DEPS raekit_common yaml-cpp)
raekit_module(sim DEPS raekit_orders mujoco::mujoco spdlog::spdlog)
raekit_module(render DEPS raekit_sim raekit_metrics raekit_osmesa PNG::PNG)
raekit_module(metrics DEPS raekit_orders)
raekit_module(motion DEPS raekit_sim raekit_ompl fcl assimp::assimp)
raekit_module(acting DEPS)
raekit_module(planning DEPS raekit_acting raekit_common Threads::Threads)
# The execution platform: commands (move, approach, suction, deliver, sense) over the World.
raekit_module(exec DEPS raekit_motion raekit_acting)
raekit_module(domain DEPS raekit_planning raekit_exec raekit_metrics)
# Trial generation (`raekit generate`): ARIAC-format trials drawn per profile, reach from domain.
raekit_module(gen DEPS raekit_domain)

file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/*.cpp)
add_executable(raekit ${app_srcs})
target_link_libraries(raekit PRIVATE raekit_gen raekit_domain raekit_render CLI11::CLI11 spdlog::spdlog)

foreach(m common orders sim render metrics motion acting planning exec domain gen)
  raekit_tests(${m} DEPS raekit_${m})
endforeach()
# The CLI tests run the binary itself.
raekit_tests(cli DEPS raekit_common raekit_render nlohmann_json::nlohmann_json)
if(TARGET test_cli)
  add_dependencies(test_cli raekit)
  # The sweep's production runner belongs to the app (it knows the CLI): tested on its own here,
  # over a stand-in executable.
  target_sources(test_cli PRIVATE ${CMAKE_SOURCE_DIR}/apps/run_process.cpp)
  target_include_directories(test_cli PRIVATE ${CMAKE_SOURCE_DIR}/apps)
  target_link_libraries(test_cli PRIVATE raekit_metrics)
endif()

if(RAEKIT_FUZZ)
  foreach(f orders results)
    add_executable(fuzz_${f} ${CMAKE_SOURCE_DIR}/fuzz/fuzz_${f}.cpp)
    target_link_libraries(fuzz_${f} PRIVATE raekit_metrics)
    target_link_options(fuzz_${f} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
foreach(b ${bench_srcs})
  get_filename_component(bn ${b} NAME_WE)
  # bench_<module> links only its module (bench_physics: sim), so a benchmark builds whenever
  # its own module does.
  string(REPLACE "bench_" "" bm ${bn})
  if(bm STREQUAL "physics")
    set(bm sim)
  endif()
  if(bm STREQUAL "planning")  # kitting rollouts: the domain module (which links planning)
    set(bm domain)
  endif()
  if(NOT TARGET raekit_${bm})
    set(bm domain)
  endif()
  add_executable(${bn} ${b})
  target_link_libraries(${bn} PRIVATE raekit_${bm} benchmark::benchmark)
  target_compile_definitions(${bn} PRIVATE RAEKIT_ARIAC_DIR="${RAEKIT_ARIAC_DIR}")
endforeach()
