"""The window's docks: lighting, lights, surfaces, and the picked point's readout."""
