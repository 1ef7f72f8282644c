# core: the pieces every library shares: error kinds, seeded distributions, statistics, Vec3 and the
# delimited-text reader (the JSON layer to come). Depends on nothing of ours.
add_library(chaserig_core STATIC random.cpp delimited_text.cpp)
target_include_directories(chaserig_core PUBLIC ${CHASERIG_SOURCE_ROOT})
target_link_libraries(chaserig_core PRIVATE chaserig_warnings)
