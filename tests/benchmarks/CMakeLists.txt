# Benchmark programs: run them by hand (see README for the figures and commands); not tests.
chaserig_benchmark(recorder SOURCES recorder_bench.cpp LIBS chaserig_experiments)
