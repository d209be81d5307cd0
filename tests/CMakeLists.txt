# Tests: unit/ (one folder per library), integration/ (multi-process), faults/ (fault injection),
# interop/ (an external DDS tool), browser/ (passid view's page in headless Chromium), layering/
# (the folders' include rules), package/ (install and .deb), benchmarks/.
if(PASSID_BUILD_TESTS)
  include(GoogleTest)
  add_subdirectory(unit)
  add_subdirectory(integration)
  add_subdirectory(faults)
  add_subdirectory(interop)
  add_subdirectory(browser)
  add_subdirectory(layering)
  add_subdirectory(package)
endif()
if(PASSID_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
