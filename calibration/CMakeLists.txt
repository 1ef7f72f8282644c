# calibration: filled in by the calibration issue.
