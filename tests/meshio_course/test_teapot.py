"""meshio_course.teapot: the patch frame (z up) mapped to the course's (y up) as the constants say,
worked by hand on the axes; `python -m meshio_course.teapot` remaking the bundled teapot.course
byte for byte; and its normals unit, outward, with no rounding noise written."""
from __future__ import annotations

import numpy as np

from meshio_course.resources import TEAPOT
from meshio_course.teapot import COURSE_OFFSET, COURSE_SCALE, build_teapot, main, to_course_frame


def test_the_patch_axes_land_on_the_course_axes():
    s, o = COURSE_SCALE, COURSE_OFFSET
    mapped = to_course_frame(np.array([[0.0, 0, 0], [1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]))
    np.testing.assert_allclose(mapped, [o, o + (s, 0, 0), o + (0, 0, -s), o + (0, s, 0)], atol=1e-12)   # z up -> y up


def test_the_command_remakes_the_bundled_teapot_byte_for_byte(tmp_path, capsys):
    out = tmp_path / "teapot.course"
    assert main([str(out)]) == 0
    assert capsys.readouterr().out == f"{out}: 529 points, 1024 faces\n"
    assert out.read_bytes() == TEAPOT.read_bytes()


def test_the_normals_are_unit_outward_and_exact_zeros_where_symmetry_puts_them():
    mesh = build_teapot()
    n, p, f = mesh.normals, mesh.points, mesh.faces
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-12)
    assert not ((np.abs(n) > 0) & (np.abs(n) < 1e-12)).any()
    # the patches are wound outward: most faces' normals point away from the body's axis (x = o_x, z = o_z)
    fn = np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])
    radial = p[f].mean(axis=1) - (COURSE_OFFSET[0], p[:, 1].mean(), COURSE_OFFSET[2])
    radial[:, 1] = 0.0
    assert np.mean(np.einsum("ij,ij->i", fn, radial) > 0) > 0.75
