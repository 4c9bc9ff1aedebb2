botlab_add_test(sim_world_test SOURCES world_test.cpp DEPS botlab_sim_world LABEL unit)
botlab_add_test(sim_lidar_test SOURCES lidar_test.cpp DEPS botlab_sim_world LABEL unit)
botlab_add_test(sim_offline_test SOURCES offline_test.cpp DEPS botlab_sim LABEL unit)
botlab_add_test(sim_realtime_test SOURCES realtime_test.cpp DEPS botlab_common botlab_serial_protocol LABEL integration TIMEOUT 60)
