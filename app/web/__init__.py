"""The web front-end: the lab in a browser tab or a Jupyter cell, served by trame (docs/web.md).

Beside `qt` (neither imports the other), on the render layer: `panel` (the lighting panel made
from the option declarations), `files` (uploads and downloads as bytes), `session` (one tab's
trame server around one ShadingScene), `launcher` (`shading-lab web`: a session process per
tab) and `jupyter` (`shading_lab.show`).  Only this package imports trame; the `web` extra
installs it.
"""
