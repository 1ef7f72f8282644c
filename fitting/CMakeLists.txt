# fitting: minimum-jerk primitives, the generative chasing model, and (issue 3) the submovement
# decomposition. Depends on nothing of ours (core/ is its shared base target).
add_subdirectory(core)
add_library(chaserig_fitting
  min_jerk.cpp
  model_params.cpp
  chasing_subject.cpp
  butterworth.cpp
  preprocess.cpp
  pulse_fit.cpp
  decompose.cpp
  stimulus_matching.cpp
  subject_features.cpp
  reach_law_fit.cpp
  target_jitter_fit.cpp
  correction_threshold_fit.cpp
  model_fit.cpp
  fit_file.cpp
)
target_include_directories(chaserig_fitting PUBLIC ${CHASERIG_SOURCE_ROOT})
target_link_libraries(chaserig_fitting PUBLIC chaserig_core nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE chaserig_warnings Threads::Threads)
