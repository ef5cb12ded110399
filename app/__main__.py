"""`python -m shading_lab`: the `shading-lab` command."""
from .cli.main import console

console()
