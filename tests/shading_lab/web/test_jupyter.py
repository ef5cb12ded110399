"""`shading_lab.show()` in a real notebook kernel (nbclient): each call an independent lab, shown as
an iframe of its page, whose state Python reads and sets; the page is served."""
from __future__ import annotations

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")

pytestmark = pytest.mark.slow

CELLS = [
    "import os\nos.environ.setdefault('VTK_DEFAULT_OPENGL_WINDOW', 'vtkEGLRenderWindow')\n"
    "import shading_lab\none = shading_lab.show()\none",
    "two = shading_lab.show(state={'ks': 0.2})\nawait one.ready\nawait two.ready\n"
    "one.state.ks = 0.9\nprint(one.state.ks, two.state.ks, one.url != two.url)",
    "import urllib.request, asyncio\n"
    "page = await asyncio.get_running_loop().run_in_executor(None, lambda: urllib.request.urlopen(one.url, "
    "timeout=60).read())\nprint(b'<html' in page.lower(), one.session.page.s_ks)",
]


def test_show_makes_independent_labs_in_a_kernel():
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in CELLS])
    client = nbclient.NotebookClient(nb, timeout=180, kernel_name="python3")
    client.execute()
    first, second, third = (cell.outputs for cell in nb.cells)
    html = first[0]["data"]["text/html"]
    assert html.startswith("<iframe src=\"http://127.0.0.1:") and "Shading Lab" in html
    assert second[0]["text"].split() == ["0.9", "0.2", "True"]
    assert third[0]["text"].split() == ["True", "0.9"]


def test_show_outside_a_notebook_says_where_it_runs():
    # it ended in trame's bare "RuntimeError: no running event loop"
    import shading_lab
    with pytest.raises(RuntimeError, match="runs in a Jupyter notebook.*shading-lab web"):
        shading_lab.show()
