"""Pictures of an episode: the top-down house, the agent's own map, videos."""
