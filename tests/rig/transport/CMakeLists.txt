icam_test(rig_transport_test
  SOURCES
    pty_link_test.cpp
    paced_pty_test.cpp
    pacer_test.cpp
    serial_port_link_test.cpp
    udp_link_test.cpp
    capture_test.cpp
    reopening_link_test.cpp
  LIBS rig_transport
  LABELS rig)
