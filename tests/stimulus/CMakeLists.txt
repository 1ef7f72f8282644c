chaserig_test(stimulus
  SOURCES schedule_test.cpp display_geometry_test.cpp headless_presenter_test.cpp
  LIBS chaserig_stimulus)
