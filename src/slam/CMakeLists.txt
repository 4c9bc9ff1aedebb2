# src/slam: filled in by its issue.
