# core: the pieces every library shares (error kinds; more to come: JSON and delimited-text
# files, statistics, seeded distributions, Vec3). Depends on nothing of ours.
add_library(chaserig_core INTERFACE)
target_include_directories(chaserig_core INTERFACE ${CHASERIG_SOURCE_ROOT})
