"""Options that several commands share."""

from pathlib import Path

import typer

RootOption = typer.Option(Path("scenes"), "--root", help="The scenes folder.")
StyleOption = typer.Option("clean", "--style", help="Scene style: clean, realistic, or realistic-no-SWITCH "
                           "(one realism factor off; see docs/realistic-style.md).")
# The evaluator's key for the noise draws; the default is public (reruns stay byte-identical). The
# environment variable keeps a host's key off the command line (and out of `ps`).
NoiseKeyOption = typer.Option(None, "--noise-key", envvar="SGOLAM_NOISE_KEY", show_default=False, help="The evaluator's key for the noise draws of a noisy "
                              "track (default: a fixed public key); run.json records its hash. A leaderboard "
                              "host sets its own, best through SGOLAM_NOISE_KEY.")
