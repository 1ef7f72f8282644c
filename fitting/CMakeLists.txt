# fitting: depends on nothing of ours. core/ is the base every library shares (chaserig_core);
# chaserig_model is the generative chasing model the simulator needs; chaserig_fitting is the
# submovement decomposition, stimulus matching and the model fit.
add_subdirectory(core)

add_library(chaserig_model
  min_jerk.cpp
  model_params.cpp
  chasing_subject.cpp
  arm_ik.cpp
)
target_include_directories(chaserig_model PUBLIC ${CHASERIG_SOURCE_ROOT})
target_link_libraries(chaserig_model PUBLIC chaserig_core nlohmann_json::nlohmann_json
  PRIVATE chaserig_warnings)

add_library(chaserig_fitting
  butterworth.cpp
  preprocess.cpp
  spike_filter.cpp
  drift.cpp
  pulse_fit.cpp
  decompose.cpp
  segment_fit.cpp
  pulse_bounds.cpp
  overlap_moves.cpp
  submovement_uncertainty.cpp
  stimulus_matching.cpp
  subject_features.cpp
  reach_law_fit.cpp
  target_jitter_fit.cpp
  correction_threshold_fit.cpp
  model_fit.cpp
  model_bootstrap.cpp
  fit_file.cpp
  chasing_features.cpp
)
target_include_directories(chaserig_fitting PUBLIC ${CHASERIG_SOURCE_ROOT})
target_link_libraries(chaserig_fitting PUBLIC chaserig_model chaserig_core
  nlohmann_json::nlohmann_json Eigen3::Eigen PRIVATE chaserig_warnings Threads::Threads)
