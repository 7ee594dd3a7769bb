icam_test(scip_protocol_tests
  SOURCES
    encoding_test.cpp
    command_parser_test.cpp
    command_builder_test.cpp
    reply_formatter_test.cpp
    reply_parser_test.cpp
    reply_parser_fault_test.cpp
    reply_parser_repair_test.cpp
  LIBS icam_protocol_scip
  LABELS protocol)
