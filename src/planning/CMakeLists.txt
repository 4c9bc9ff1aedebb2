# src/planning: filled in by its issue.
