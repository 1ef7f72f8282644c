# core: the pieces every library shares (error kinds, seeded distributions; more to come: JSON
# and delimited-text files, statistics, Vec3). Depends on nothing of ours.
add_library(chaserig_core STATIC random.cpp)
target_include_directories(chaserig_core PUBLIC ${CHASERIG_SOURCE_ROOT})
target_link_libraries(chaserig_core PRIVATE chaserig_warnings)
