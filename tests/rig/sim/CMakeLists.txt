# rig/sim as a whole: determinism of lockstep runs (label mission: it flies the room three times).
icam_test(rig_sim_determinism_test SOURCES determinism_test.cpp LIBS LABELS mission TIMEOUT 900)
add_dependencies(rig_sim_determinism_test benchrig)

# The port plan (which port each wire gets, and the usage errors), the latency figures, the
# wire on a serial port following the twin's bit rate, the scenario laser's model table.
icam_test(rig_sim_unit_test SOURCES port_plan_test.cpp latency_summary_test.cpp wire_serial_test.cpp laser_model_test.cpp LIBS rig_sim LABELS rig)
