# wbc::ReferenceTimeline <-> References messages: round trip, rejected parts, plan assembly.
passid_add_test(test_reference_messages SOURCES test_reference_messages.cpp
  LIBS passid::wbc_messages)
