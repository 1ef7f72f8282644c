# sim and fault: the simulated subject (the generative chasing model) and a faulty device around
# it, for testing. Its own target, so real drivers never link the model.
add_library(chaserig_sim
  capture_frame.cpp
  sim_source.cpp
  sim_truth.cpp
  ../fault/fault_source.cpp
)
target_link_libraries(chaserig_sim PUBLIC chaserig_acquisition chaserig_model
  PRIVATE chaserig_warnings)
