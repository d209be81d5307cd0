# wbc::ReferenceTimeline <-> References messages: round trip, rejected parts, plan assembly.
passid_add_test(test_reference_messages SOURCES test_reference_messages.cpp
  LIBS passid::wbc_messages)
# RobotState -> q, v with and without the ground-truth base; the IMU fields.
passid_add_test(test_state_messages SOURCES test_state_messages.cpp LIBS passid::wbc_messages)
