"""sgolam: Multi-Object Goal Navigation (MultiON) evaluation in MuJoCo-rendered houses."""

__version__ = "0.1.0"
