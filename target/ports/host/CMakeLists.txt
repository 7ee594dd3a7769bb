# The host port: hal::Uart over tty fds with the board's finite buffers, clocks, and the
# icam-host program that runs both boards (lockstep with the rig, or wall clock).
# termios2 on its own: the rig's tty transport sets and reads the same rates with it.
add_library(icam_host_termios2 STATIC tty_termios2.cpp)
set_target_properties(icam_host_termios2 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(icam_host_termios2 PRIVATE ${ICAM_WARNINGS} ${ICAM_FIRMWARE_FLAGS})
target_include_directories(icam_host_termios2 PUBLIC ${PROJECT_SOURCE_DIR})

add_library(icam_port_host STATIC fd_uart.cpp tty.cpp udp_socket.cpp param_overrides.cpp)
set_target_properties(icam_port_host PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(icam_port_host PRIVATE ${ICAM_WARNINGS} ${ICAM_FIRMWARE_FLAGS})
target_include_directories(icam_port_host PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(icam_port_host PUBLIC icam_host_termios2 icam_target_apps)

icam_firmware_executable(icam-host icam_host_main.cpp)
target_link_libraries(icam-host PRIVATE icam_port_host icam_target_apps icam_protocol_lockstep)
