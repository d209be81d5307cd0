# passid_wbc_messages: conversions between the DDS types (idl/) and the math libraries' types
# (states as q/v vectors, reference timelines). Components use it; the libraries stay DDS-free.
add_library(passid_wbc_messages
  src/state_messages.cpp
  src/reference_messages.cpp)
add_library(passid::wbc_messages ALIAS passid_wbc_messages)
target_include_directories(passid_wbc_messages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(passid_wbc_messages PUBLIC passid::wbc passid::estimation passid::msgs)
