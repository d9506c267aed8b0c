"""Navigable space, exact geodesics, the fine distance grid, their on-disk cache and house statistics."""
