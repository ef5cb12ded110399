"""`python -m meshio_course`: the `course-mesh` command."""
import sys

from .cli.main import main

sys.exit(main())
