# Flies one pty mission (room.yaml, lockstep) with the sanitized benchrig and icam-host of
# build_sanitized.cmake, and fails on a failed mission or on any sanitizer report from
# either process (each writes its reports to OUT/asan.<pid>; UB aborts at the first one).
# cmake -DSAN_DIR=... -DSCENARIO=... -DOUT=... -P run_sanitized.cmake
foreach(v SAN_DIR SCENARIO OUT)
  if(NOT ${v})
    message(FATAL_ERROR "run_sanitized.cmake: ${v} is not set")
  endif()
endforeach()
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
# The children inherit the environment: the firmware's reports land beside the rig's.
set(ENV{ASAN_OPTIONS} "log_path=${OUT}/asan:detect_leaks=1:abort_on_error=0")
set(ENV{UBSAN_OPTIONS} "log_path=${OUT}/ubsan:print_stacktrace=1:halt_on_error=1")
execute_process(COMMAND ${SAN_DIR}/rig/cli/benchrig run ${SCENARIO} --out ${OUT}/run --quiet
                        --icam-host ${SAN_DIR}/target/ports/host/icam-host
                RESULT_VARIABLE rc)
file(GLOB reports ${OUT}/asan.* ${OUT}/ubsan.*)
foreach(r ${reports})
  file(READ ${r} text)
  message("${r}:\n${text}")
endforeach()
if(reports)
  message(FATAL_ERROR "sanitizer reports: ${reports}")
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the sanitized mission failed: benchrig exited ${rc}")
endif()
