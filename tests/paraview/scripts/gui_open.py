"""For the ParaView GUI (`paraview --script=THIS --exit`), with THIS's arguments in the
environment (SL_LOADER, SL_FILE, SL_OUT): the loader, then File > Open's choice of reader for
SL_FILE, and what it read, written to SL_OUT as JSON."""
import json
import os
import runpy

runpy.run_path(os.environ["SL_LOADER"])
from paraview import simple  # noqa: E402

source = simple.OpenDataFile(os.environ["SL_FILE"])
source.UpdatePipeline()
info = source.GetDataInformation()
with open(os.environ["SL_OUT"], "w") as f:
    json.dump({"reader": source.GetXMLName(), "points": info.GetNumberOfPoints(),
               "cells": info.GetNumberOfCells()}, f)
