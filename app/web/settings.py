"""What `shading-lab web`'s front door and its session processes share, and nothing heavy.

The environment variable ENV carries a session process's settings (JSON: mesh, host, idle,
max_upload, spare), so that trame's own argument parser sees no option of ours; CLAIM is the
line the front door writes on a spare session's stdin when a tab takes it (`process.py`).
The defaults live here so that the front door starts without importing trame or VTK: it
prints its address while its first session is still being made (docs/web.md).
"""
from __future__ import annotations

__all__ = ["ENV", "CLAIM", "IDLE", "MAX_UPLOAD"]

ENV = "SHADING_LAB_WEB_SESSION"
CLAIM = b"claim\n"
IDLE = 20                               # seconds a session waits for a (returning) client before it stops
MAX_UPLOAD = 64 * 1024 * 1024           # bytes of one uploaded mesh
