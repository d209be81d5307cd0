# wbc::ReferenceTimeline <-> References messages: round trip, rejected parts, plan assembly.
if(NOT TARGET passid_wbc_messages)
  return()
endif()
passid_add_test(test_reference_messages SOURCES test_reference_messages.cpp
  LIBS passid_wbc_messages)
