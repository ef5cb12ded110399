"""GUI tests (pytest-qt, real widgets under Xvfb)."""
