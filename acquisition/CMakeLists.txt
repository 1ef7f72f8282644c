# acquisition: filled in by the foundation issue.
