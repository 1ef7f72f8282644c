chaserig_test(fitting
  SOURCES min_jerk_test.cpp chasing_subject_test.cpp model_params_test.cpp preprocess_test.cpp
    decompose_test.cpp li_square_test.cpp
  LIBS chaserig_fitting)
