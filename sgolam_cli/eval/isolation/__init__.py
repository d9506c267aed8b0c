"""Plug-in agents in a process of their own: the host, the worker's proxy, the wire between them, the sandbox and its process cap."""
