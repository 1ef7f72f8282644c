# core: the pieces every library shares: error kinds, seeded distributions, statistics, a time
# column's sample rate, Vec3, the JSON layer, the delimited-text reader and parallel_for. Depends
# on nothing of ours.
add_library(chaserig_core STATIC random.cpp json_file.cpp delimited_text.cpp ks_test.cpp)
target_include_directories(chaserig_core PUBLIC ${CHASERIG_SOURCE_ROOT})
target_link_libraries(chaserig_core PUBLIC nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE chaserig_warnings)
