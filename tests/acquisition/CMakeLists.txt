chaserig_test(acquisition
  SOURCES clock_test.cpp device_uri_test.cpp session_files_test.cpp sim_source_test.cpp
          capture_frame_test.cpp sim_truth_test.cpp
  LIBS chaserig_acquisition)
