# Tests of target/drivers/scip: the SCIP client against a scripted Hokuyo written in the test
# (raw bytes typed from scip2.md), a fake UART and a clock the test advances.
icam_test(target_driver_scip_tests
  SOURCES
    scip_wire_test.cpp
    stamp_unwrapper_test.cpp
    scan_geometry_test.cpp
    scip_client_connect_test.cpp
    scip_client_stream_test.cpp
    scip_client_soak_test.cpp
    scip_client_bit_rate_test.cpp
  LIBS icam_target_driver_scip
  LABELS target)
