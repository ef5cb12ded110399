"""The application's pure core (NumPy only, no VTK, no Qt): the shading state (`state.py`), the
course and orbit cameras and the model matrix (`camera.py`), what is shaded (`geometry.py`) and
the one Phong formula (`phong.py`) and picking (`picking.py`).  Both the VTK scene and the tests'
NumPy oracle build on it."""
