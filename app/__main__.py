"""`python -m shading_lab`: the `shading-lab` command."""
import sys

from .cli.main import main

sys.exit(main())
