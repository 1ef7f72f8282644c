# Synthetic chasing sessions with ground truth and the truth-started refit, shared by the
# fitting tests and the benchmarks.
add_library(chaserig_synthetic_chasing STATIC synthetic_chasing.cpp truth_started_fit.cpp)
target_include_directories(chaserig_synthetic_chasing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chaserig_synthetic_chasing PUBLIC chaserig_fitting PRIVATE chaserig_warnings)

chaserig_test(fitting
  SOURCES min_jerk_test.cpp chasing_subject_test.cpp model_params_test.cpp preprocess_test.cpp
    decompose_test.cpp li_square_test.cpp robustness_test.cpp
    uncertainty_test.cpp arm_ik_test.cpp partial_pulse_test.cpp
    overlapping_reaches_test.cpp pulse_fit_test.cpp truth_started_fit_test.cpp
  LIBS chaserig_synthetic_chasing chaserig_fitting)

chaserig_test(fitting_model
  SOURCES stimulus_matching_test.cpp model_fit_test.cpp fit_file_test.cpp
    model_bootstrap_test.cpp
  LIBS chaserig_synthetic_chasing chaserig_fitting)
