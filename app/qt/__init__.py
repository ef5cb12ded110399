"""The Qt layer: the window (`window.py`), its docks (`panels/`), loading off the GUI thread
(`loading.py`), persisted settings (`settings.py`), and the display probe (`display.py`, which
imports no Qt)."""
