"""The `shading-lab` command line: `main.py` (the window, or its headless fallback) and
`render.py` (`shading-lab render`, offscreen, no Qt)."""
