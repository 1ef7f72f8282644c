# Tests of the shared base library chaserig_core (fitting/core): seeded distributions, statistics,
# the JSON layer and the delimited-text reader.
chaserig_test(core
  SOURCES random_test.cpp statistics_test.cpp json_file_test.cpp delimited_text_test.cpp
    ks_test_test.cpp
  LIBS chaserig_core)
