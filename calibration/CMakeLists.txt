# calibration: filled in by the foundation issue.
