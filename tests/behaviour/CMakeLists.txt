tbots_test(behaviour_test LABEL unit
  SOURCES absent_teammates_test.cpp arena_frame_test.cpp transitions_test.cpp ring_test.cpp mode_machine_test.cpp
          team_trail_test.cpp start_assignment_test.cpp ground_fixes_test.cpp
  DEPS tbots_behaviour)
