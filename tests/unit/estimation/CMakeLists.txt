# estimation::BaseEstimator against the Bullet plant's ground truth (standing, walking, the
# hardware profile), its contact hysteresis, its unsupported drift and its bad inputs.
passid_add_test(test_base_estimator SOURCES test_base_estimator.cpp LIBS passid::inprocess)
