"""Example plug-ins for `sgolam eval`: an Agent class and a Gymnasium-style policy.

Run them from the checkout's root (the current folder is importable for ``--agent`` specs):

    sgolam eval episodes/minival.json --agent examples.my_agent:MyAgent
    sgolam eval episodes/minival.json --agent gym:examples.my_policy:policy
"""
