chaserig_test(acquisition
  SOURCES clock_test.cpp device_uri_test.cpp session_files_test.cpp sim_source_test.cpp
          capture_frame_test.cpp sim_truth_test.cpp pipeline_test.cpp frame_mapping_test.cpp
  LIBS chaserig_devices chaserig_sim chaserig_acquisition)
