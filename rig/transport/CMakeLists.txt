# rig/transport: the wires between the rig and the boards (pty, serial port, UDP), their
# pacing at the line's bit rate, and the capture of every byte.
icam_rig_library(rig_transport
  transport_error.cpp
  termios_rate.cpp
  pty_link.cpp
  serial_port_link.cpp
  udp_link.cpp
  reopening_link.cpp
  pacer.cpp
  capture.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(rig_transport PUBLIC PkgConfig::SERIALPORT Boost::headers Threads::Threads
                      icam_host_termios2)
