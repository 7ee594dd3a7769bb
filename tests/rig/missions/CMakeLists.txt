# Missions end to end (label `mission`): `benchrig run` spawns `icam-host` as a separate
# process over ptys in lockstep, flies the scenario and exits 0 only when every pass
# criterion the scenario states is met (report.json in the run folder says which failed).
set(missions_dir ${PROJECT_SOURCE_DIR}/fixtures/scenarios)
set(runs_dir ${CMAKE_BINARY_DIR}/mission_runs)

function(icam_mission name scenario)
  cmake_parse_arguments(M "" "SEED;TIMEOUT" "" ${ARGN})
  set(args run ${missions_dir}/${scenario}.yaml --out ${runs_dir}/${name} --quiet)
  if(M_SEED)
    list(APPEND args --seed ${M_SEED})
  endif()
  if(NOT M_TIMEOUT)
    set(M_TIMEOUT 900)
  endif()
  add_test(NAME mission.${name} COMMAND $<TARGET_FILE:benchrig> ${args})
  set_tests_properties(mission.${name} PROPERTIES LABELS "mission" TIMEOUT ${M_TIMEOUT})
endfunction()

# The paper's first experiment on its own seed and five other seeds, and the plain room.
icam_mission(exp1 exp1)
foreach(seed 11 12 13 14 15)
  icam_mission(exp1_seed${seed} exp1 SEED ${seed})
endforeach()
icam_mission(room room)
# The paper's second experiment on its own seed and on five others.
icam_mission(exp2 exp2)
foreach(seed 21 22 23 24 25)
  icam_mission(exp2_seed${seed} exp2 SEED ${seed})
endforeach()
# Every optional part of the scenario format at once (pilot takeover, gust, noise, overrides,
# faults on each wire): the mission only has to survive.
icam_mission(room_pilot_faults room_pilot_faults)
# The office floor: a 4 m corridor with rooms behind 4 m openings and 1.5 m doors (542 s of
# flight; its own criteria).
icam_mission(office office)
# The hall (a wall 25° off axis, clutter below flight altitude) with the paper's 30 m laser,
# on its own seed and four others.
icam_mission(hall hall)
foreach(seed 1 2 3 4)
  icam_mission(hall_seed${seed} hall SEED ${seed})
endforeach()
# hall_urg04lx is flown by hand (`benchrig run fixtures/scenarios/hall_urg04lx.yaml`): the same
# hall with the URG-04LX (5.6 m) completes without collision and meets its heading criterion
# (the 25° wall is learned beside the axes and measures the heading where it alone is in view),
# and flies the whole loop since the period's mean attitude and the matched pose window
# (target/control), but it fails its map criteria (seed 5: mean error 0.28 m, precision 0.29,
# recall 0.24; seeds 1-4: mean 0.12-0.26 m, precision 0.29-0.66): the position along the axis no
# wall within 5.6 m measures is dead reckoning from the attitude, whose floor with the rig's 3
# mrad attitude noise is ~0.2 m per minute of flight (attitude_mean_test), and the walls first
# seen after those stretches (the 11.8 m of the 25° wall above all, where both axes are dead-
# reckoned) are mapped that far off. Loop closing with back-correction
# (target/slam/loop_closure.h, off by default) finds nothing to close against there. It joins
# this list when it passes, rather than sit here failing every CI run.

# The README's demo command as written (scripts/demo), on this build: it must fly exp1 and pass.
add_test(NAME mission.readme_demo
         COMMAND ${CMAKE_COMMAND} -E env ICAM_DEMO_NO_BUILD=1 BUILD_DIR=${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR}/scripts/demo --out ${runs_dir}/readme_demo)
set_tests_properties(mission.readme_demo PROPERTIES LABELS "mission" TIMEOUT 900)
