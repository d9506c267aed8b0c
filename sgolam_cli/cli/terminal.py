"""Where the commands print: results on stdout, progress, problems and notes on stderr.

Nothing printed is read as rich markup, emoji codes or highlighted: what is printed holds users'
paths and names (a folder ``run[/x]`` is a name, not a closing tag)."""

from rich.console import Console

out = Console(soft_wrap=True, markup=False, emoji=False, highlight=False)
err = Console(stderr=True, markup=False, emoji=False, highlight=False)
