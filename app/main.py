"""`shading-lab` entry point: `shading-lab render ...` (headless) or `shading-lab [FILE]` (the window)."""
from __future__ import annotations

import sys


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] == "render":
        from .render import main as render_main
        return render_main(argv[1:])
    from .window import main as window_main
    return window_main(argv)


if __name__ == "__main__":
    sys.exit(main())
