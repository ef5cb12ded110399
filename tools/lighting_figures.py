"""The pictures of docs/lighting.md, each made by `shading-lab render`: `python -m tools.lighting_figures`.

Every panel is one `shading-lab render` command (printed, and listed in docs/lighting.md);
this script only runs them and sets the panels side by side with a caption under each.
"""
from __future__ import annotations

import shlex
import subprocess
import sys
import tempfile
from pathlib import Path

from PIL import Image, ImageDraw

from meshio_course.files import atomic_path

DOCS = Path(__file__).resolve().parents[1] / "docs"
SIZE = "320x240"

FIGURES = {
    "lighting_phong_blinn.png": [
        ("Phong, shininess 32", ["--specular", "phong", "--shininess", "32"]),
        ("Blinn-Phong, shininess 128", ["--specular", "blinn", "--shininess", "128"]),
        ("Blinn-Phong, shininess 32", ["--specular", "blinn", "--shininess", "32"]),
    ],
    "lighting_attenuation.png": [
        ("no attenuation", ["--light", "0.6,0.9,1.2:att=1,0,0"]),
        ("att = 1/(1 + 0.5 d^2)", ["--light", "0.6,0.9,1.2:att=1,0,0.5"]),
        ("att = 1/(1 + 2 d^2)", ["--light", "0.6,0.9,1.2:att=1,0,2"]),
    ],
    "lighting_spot.png": [
        ("spot, cutoff 10, exponent 0", ["--ka", "0.15", "--light", "0,0,3:spot=0,0,-1:cutoff=10:exponent=0"]),
        ("spot, cutoff 10, exponent 300", ["--ka", "0.15", "--light", "0,0,3:spot=0,0,-1:cutoff=10:exponent=300"]),
        ("three lights: warm, blue, spot", ["--light", "2,1.5,3:ld=0.8,0.6,0.3:la=0.05,0.03,0",
                                            "--light=-3,0.5,1:directional:ld=0.2,0.3,0.9:la=0,0,0.1",
                                            "--light",
                                            "0.3,2.5,1.5:spot=-0.3,-2.5,-1.5:cutoff=25:exponent=6:la=0,0,0"]),
    ],
}
SPHERE_LEVELS = (1, 2, 3, 4)
SPHERE_MODES = ("flat", "gouraud", "phong")


def _render(args, out: Path) -> str:
    cmd = ["shading-lab", "render", *args, "-o", str(out), "--size", SIZE]
    subprocess.run([sys.executable, "-m", "shading_lab", *cmd[1:]], check=True)
    return " ".join(shlex.quote(a) for a in cmd[:-4] + ["-o", out.name, "--size", SIZE])


def _grid(panels, columns: int) -> Image.Image:
    """Panels (image, caption) in rows of `columns`, a caption strip under each."""
    w, h = panels[0][0].size
    strip = 22
    rows = (len(panels) + columns - 1) // columns
    sheet = Image.new("RGB", (columns * w, rows * (h + strip)), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    for k, (img, caption) in enumerate(panels):
        x, y = (k % columns) * w, (k // columns) * (h + strip)
        sheet.paste(img, (x, y))
        draw.text((x + 6, y + h + 5), caption, fill=(0, 0, 0))
    return sheet


def _save(sheet: Image.Image, name: str) -> None:
    with atomic_path(DOCS / name, ".png") as tmp:
        sheet.save(tmp, format="PNG")
    print(f"wrote docs/{name}")


def main() -> int:
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for name, panels in FIGURES.items():
            made = []
            for k, (caption, args) in enumerate(panels):
                out = tmp / f"{Path(name).stem}_{k}.png"
                print(_render(args, out))
                made.append((Image.open(out).convert("RGB"), caption))
            _save(_grid(made, len(made)), name)
        made = []
        for mode in SPHERE_MODES:
            for level in SPHERE_LEVELS:
                out = tmp / f"sphere_{mode}_{level}.png"
                print(_render(["--surface", "sphere-tetra", "--level", str(level), "--interp", mode,
                               "--ka", "0.15", "--ks", "0.6", "--shininess", "20"], out))
                made.append((Image.open(out).convert("RGB"), f"{mode}, level {level}"))
        _save(_grid(made, len(SPHERE_LEVELS)), "lighting_subdivided_sphere.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
