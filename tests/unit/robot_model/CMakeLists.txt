# Checks config/robots/talos/ (our TALOS URDF and YAML) against the reference data when present.
passid_add_test(test_talos_model SOURCES test_talos_model.cpp LIBS urdfdom::urdfdom_model yaml-cpp)
