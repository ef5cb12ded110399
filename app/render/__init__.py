"""The rendering layer (VTK, no Qt): the scene kept in step with the state (`scene.py`, with
`drawable.py`, `stand_ins.py`, `vtk_camera.py`, `vtk_lighting.py`, `light_loop.py`, `cull.py`),
how a mesh goes on screen (`mesh_plan.py`), still frames of large meshes
(`still_renderer.py`), background threads (`threads.py`), offscreen
pictures (`headless.py`), level of detail (`lod.py`), adaptive tessellation (`tessellation.py`),
overlay actors (`overlays.py`) and image files (`images.py`)."""
