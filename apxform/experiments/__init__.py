"""The thesis's search-and-rescue experiments."""
