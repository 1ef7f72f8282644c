# stimulus: filled in by the foundation issue.
