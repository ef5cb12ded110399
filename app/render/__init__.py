"""The rendering layer (VTK, no Qt): the scene kept in step with the state (`scene.py`), offscreen
pictures (`headless.py`), level of detail (`lod.py`), adaptive tessellation (`tessellation.py`),
overlay actors (`overlays.py`) and image files (`images.py`)."""
