# benchmarks/: the performance figures of issue 9 (docs/performance.md; scripts/bench runs
# them all and prints one table). Google Benchmark binaries print figures, they assert
# nothing: the table compares them with their targets.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "benchmarks: Google Benchmark not found (libbenchmark-dev), skipped")
  return()
endif()

function(icam_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  set_target_properties(${name} PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_compile_options(${name} PRIVATE ${ICAM_WARNINGS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${B_LIBS})
endfunction()

# The exp1-like loop of scans (the SLAM tests' analytic caster, compiled here so the
# benchmarks do not need the test tree) and the stage-by-stage runner.
add_library(icam_bench_slam_loop STATIC
  exp1_loop.cpp
  slam_stages.cpp
  ${PROJECT_SOURCE_DIR}/tests/target/slam/sim_world.cpp)
set_target_properties(icam_bench_slam_loop PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(icam_bench_slam_loop PRIVATE ${ICAM_WARNINGS})
target_include_directories(icam_bench_slam_loop PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(icam_bench_slam_loop PUBLIC icam_target_slam icam_target_heading)

# 1. SLAM step per scan: nanoseconds (Google Benchmark) and instructions (callgrind driver).
icam_benchmark(bench_slam_step SOURCES bench_slam_step.cpp
  LIBS icam_bench_slam_loop benchmark::benchmark)
icam_benchmark(slam_step_instructions SOURCES slam_step_instructions.cpp
  LIBS icam_bench_slam_loop)

# 4. SCIP codec and quad link throughput.
icam_benchmark(bench_codecs SOURCES bench_codecs.cpp
  LIBS icam_protocol_scip icam_protocol_quadlink icam_protocol_framing benchmark::benchmark)

# 3. The Hokuyo twin (needs the rig).
if(NOT ICAM_BOARD_ONLY)
  icam_benchmark(bench_hokuyo SOURCES bench_hokuyo.cpp
    LIBS rig_devices_hokuyo rig_world benchmark::benchmark)
  # Its timing as a client of `benchrig hokuyo` sees it: hokuyo_timing path/to/benchrig.
  icam_benchmark(hokuyo_timing SOURCES hokuyo_timing.cpp LIBS rig_conform rig_sim)
  target_compile_definitions(hokuyo_timing PRIVATE ICAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# 2. Flash and static RAM per board: the Cortex-M4 build of every firmware source with the
# board images of target/ports/cortexm (tests/build_rules/arm_build.sh), plus the largest
# static objects of each image. Not built by default: `cmake --build B --target firmware_size`.
get_property(icam_fw_libs GLOBAL PROPERTY ICAM_FIRMWARE_LIBS)
set(icam_fw_sources "")
foreach(lib IN LISTS icam_fw_libs)
  get_target_property(lib_sources ${lib} SOURCES)
  get_target_property(lib_dir ${lib} SOURCE_DIR)
  foreach(s IN LISTS lib_sources)
    if(IS_ABSOLUTE ${s})
      list(APPEND icam_fw_sources ${s})
    else()
      list(APPEND icam_fw_sources ${lib_dir}/${s})
    endif()
  endforeach()
endforeach()
add_custom_target(firmware_size
  COMMAND ${PROJECT_SOURCE_DIR}/tests/build_rules/arm_build.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/cortexm ${icam_fw_sources}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/board_ram.sh ${CMAKE_CURRENT_BINARY_DIR}/cortexm
  VERBATIM USES_TERMINAL)
