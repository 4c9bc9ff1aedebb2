botlab_add_test(logtools_test SOURCES logtools_test.cpp odometry_drift_test.cpp DEPS botlab_logtools LABEL unit)
