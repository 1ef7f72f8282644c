# stimulus: display geometry, the jump schedule, and the presenters that show it on the rig clock.
add_library(chaserig_stimulus
  display_geometry.cpp
  schedule.cpp
  headless_presenter.cpp
)
target_include_directories(chaserig_stimulus PUBLIC ${CHASERIG_SOURCE_ROOT})
target_link_libraries(chaserig_stimulus PUBLIC chaserig_acquisition nlohmann_json::nlohmann_json
  PRIVATE chaserig_warnings)
