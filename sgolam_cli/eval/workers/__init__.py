"""Where episodes run: the backend choice, the scheduler and the pools of workers (local processes, Ray)."""
