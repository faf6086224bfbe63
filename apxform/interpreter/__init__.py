"""A reference interpreter with Jason's reasoning cycle."""
