"""Regenerate tests/baselines/*.png from the cases in tests/shading_lab/render/test_scene_baselines.py.

    python -m tools.make_baselines [NAME ...]      (all cases when none is named)
"""
from __future__ import annotations

import os
import sys

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")   # before VTK loads

from shading_lab.render.images import save_image  # noqa: E402
from tests.helpers import BASELINES  # noqa: E402
from tests.shading_lab.render.test_scene_baselines import CASES, render_case  # noqa: E402


def main(argv=None) -> int:
    names = list(argv if argv is not None else sys.argv[1:]) or list(CASES)
    unknown = [n for n in names if n not in CASES]
    if unknown:
        print(f"make_baselines: error: unknown case(s) {', '.join(unknown)}; known: {', '.join(CASES)}",
              file=sys.stderr)
        return 2
    BASELINES.mkdir(parents=True, exist_ok=True)
    for name in names:
        img = render_case(name)
        save_image(BASELINES / f"{name}.png", img)
        print(f"wrote {BASELINES / (name + '.png')} {img.shape[1]}x{img.shape[0]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
