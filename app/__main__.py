"""`python -m shading_lab`: the `shading-lab` command."""
import sys

from .cli.main import console

sys.exit(console())
