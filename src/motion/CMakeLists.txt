# src/motion: filled in by its issue.
