# Benchmark programs: run them by hand (see README for the figures and commands); not tests.
chaserig_benchmark(recorder SOURCES recorder_bench.cpp LIBS chaserig_experiments)
chaserig_benchmark(model_recovery
  SOURCES model_recovery_bench.cpp
  LIBS chaserig_synthetic_chasing chaserig_fitting)
