# CTest fixture: configures this source tree a second time in SAN_DIR with AddressSanitizer
# and UndefinedBehaviorSanitizer (g++, -fno-sanitize-recover: the first UB report aborts)
# and builds only the two programs a pty mission runs, benchrig and icam-host. Tests,
# benchmarks and the fuzzers are left out of that tree.
# cmake -DSOURCE_DIR=... -DSAN_DIR=... [-DLAUNCHER=ccache] [-DCXX=...] [-DCC=...] -P build_sanitized.cmake
foreach(v SOURCE_DIR SAN_DIR)
  if(NOT ${v})
    message(FATAL_ERROR "build_sanitized.cmake: ${v} is not set")
  endif()
endforeach()
# -fno-sanitize=vptr: UBSan's dynamic-type check needs the RTTI that protocol/ and target/ are
# built without (-fno-rtti); the rig's code would not link against their classes.
set(flags "-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
set(args -S ${SOURCE_DIR} -B ${SAN_DIR} -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
         -DICAM_BUILD_TESTS=OFF -DICAM_BUILD_BENCHMARKS=OFF
         "-DCMAKE_CXX_FLAGS=${flags}" "-DCMAKE_C_FLAGS=${flags}"
         "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
if(CXX)
  list(APPEND args -DCMAKE_CXX_COMPILER=${CXX})
endif()
if(CC)
  list(APPEND args -DCMAKE_C_COMPILER=${CC})
endif()
if(LAUNCHER)
  list(APPEND args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER} -DCMAKE_C_COMPILER_LAUNCHER=${LAUNCHER})
endif()
execute_process(COMMAND ${CMAKE_COMMAND} ${args} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the sanitized build failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${SAN_DIR} -j2 --target benchrig icam-host RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the sanitized benchrig and icam-host failed")
endif()
