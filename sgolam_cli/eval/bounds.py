"""The range of every count option, in one place (the options' help and the README give them).

No option may ask for more than the machine can hold: a count is refused (bad input, exit 2)
outside its range, before anything is allocated or started.
"""

MAX_LIMIT = 1_000_000  # --limit: episodes (an episode file under its size cap holds fewer)
MAX_RESAMPLES = 1_000_000  # compare --resamples: 8 MB of means per metric and group at this
MAX_WORKERS = 1024  # --workers with the ray backend: actors of a cluster
LOCAL_WORKERS_PER_CORE = 4  # --workers with the local backend: at most this many per core, each a renderer
MAX_STEPS = 1_000_000  # bench --steps: steps timed, about an hour at this
MAX_ROUNDS = 100  # bench --rounds: repeats of every configuration
MAX_SCENES = 10_000  # scenes generate --count: a few GB of scene folders at this
MAX_AGENT_MEMORY_GB = 1024  # eval --agent-memory: GiB a plug-in's process may use
MAX_EPISODES = 1_000_000  # episodes generate --count: an episode file under its size cap holds fewer
