# Benchmark programs: run them by hand (see README for the figures and commands); not tests.
chaserig_benchmark(recorder SOURCES recorder_bench.cpp LIBS chaserig_experiments)
# The decomposition: accuracy against synthetic ground truth (a table) and speed (Google Benchmark).
chaserig_benchmark(decompose_accuracy SOURCES decompose_accuracy.cpp
  LIBS chaserig_synthetic_chasing chaserig_fitting)
# The same through the files and commands a user runs: chaserig generate, then chaserig fit.
chaserig_benchmark(recorded_accuracy SOURCES recorded_accuracy.cpp
  LIBS chaserig_synthetic_chasing chaserig_fitting)
chaserig_benchmark(decompose_speed SOURCES decompose_speed.cpp
  LIBS chaserig_synthetic_chasing chaserig_fitting)
chaserig_benchmark(model_recovery
  SOURCES model_recovery_bench.cpp
  LIBS chaserig_synthetic_chasing chaserig_fitting)
chaserig_benchmark(soak SOURCES soak_bench.cpp LIBS chaserig_experiments)
# Calibration: AprilTag detection time and screen-pose accuracy against noise.
chaserig_benchmark(calibration
  SOURCES calibration_benchmark.cpp
  LIBS chaserig_synthetic_camera)
# The window presenter: CPU per frame and a real-time run's refresh rate and drops (Xvfb).
chaserig_benchmark(presenter_window SOURCES presenter_window_bench.cpp LIBS chaserig_stimulus)
# The HID report parser: reports per second on real pen and touch descriptors.
chaserig_benchmark(hid_parser SOURCES hid_parser_bench.cpp LIBS chaserig_device_hid)
# The NatNet driver: parser throughput and packet-arrival-to-writer latency through the emulator.
chaserig_benchmark(natnet SOURCES natnet_bench.cpp
  LIBS chaserig_natnet_emulator chaserig_devices chaserig_device_natnet chaserig_acquisition)
# The camera tracker: frames per second of the blob and AprilTag fingertip detectors.
chaserig_benchmark(camera SOURCES camera_bench.cpp
  LIBS chaserig_camera_scene chaserig_device_camera)
chaserig_benchmark(camera_accuracy SOURCES camera_accuracy_bench.cpp
  LIBS chaserig_rendered_session)
