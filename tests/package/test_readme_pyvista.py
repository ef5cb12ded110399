"""The README's section for PyVista users: each of its snippets runs as printed, in a fresh process
and an empty folder, and says what the text around it says (normals active, the Plotter's pixels
those of `render_image`, an array of the stated shape)."""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
ENV = dict(os.environ, VTK_DEFAULT_OPENGL_WINDOW="vtkEGLRenderWindow")

# what each snippet, in order, is checked for after it ran (in its own namespace)
CHECKS = [
    "assert poly.point_data.active_normals_name == 'Normals' and poly.n_cells == 1024\n",
    "import numpy as np\n"
    "from shading_lab.render.headless import render_image\n"
    "expect = render_image(meshio_course.read(TEAPOT), state, (400, 300))\n"
    "assert np.array_equal(image, expect), np.abs(image.astype(int) - expect).max()\n"
    "import PIL.Image\n"
    "assert np.array_equal(np.asarray(PIL.Image.open('teapot-blinn.png')), expect)\n",
    "assert image.shape == (300, 400, 3) and str(image.dtype) == 'uint8'\n",
]


def snippets() -> list[str]:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("## For PyVista users", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"```python\n(.*?)```", section, re.S)


def test_the_section_has_a_snippet_for_each_check():
    assert len(snippets()) == len(CHECKS)


@pytest.mark.slow
@pytest.mark.parametrize("index", range(len(CHECKS)))
def test_each_snippet_runs_and_does_what_the_readme_says(index, tmp_path):
    code = snippets()[index] + CHECKS[index]
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=ENV, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
