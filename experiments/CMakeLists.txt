# experiments: filled in by the foundation issue.
