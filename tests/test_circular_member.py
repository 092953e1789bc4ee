"""``CircularMember``: an n-gon prism between two points, cut at the waterline.

Checked against the prism's closed-form geometry, not moorsim output: an ``n``-gon inscribed
in a circle of radius ``r`` has area ``A = (n / 2) r^2 sin(2 pi / n)``; a prism of it cut by a
plane that crosses all its side edges (and neither end cap) has the volume ``A`` times the
axis length below the plane, and its section by a plane at angle ``alpha`` to the axis's normal
plane is ``A / cos(alpha)``: for the waterplane, ``A / |u_z|`` with ``u`` the axis direction.
"""
from __future__ import annotations

import numpy as np
import pytest

from moorsim.errors import GeometryError
from moorsim.hydro.meshes import mesh_from_panels, semisubmersible
from moorsim.hydro.panel_union import union_panels
from moorsim.hydro.panels import panel_centroids
from moorsim.hydro.primitives import CircularMember


def _closure(quads):
    """Divergence-theorem volumes (x, y, z) and the sum of n dA (Capytaine's area centroids)."""
    mesh = mesh_from_panels(quads, "member")
    c, n, a = mesh.faces_centers, mesh.faces_normals, mesh.faces_areas
    return np.array([np.sum(c[:, k] * n[:, k] * a) for k in range(3)]), (n * a[:, None]).sum(axis=0)


def _polygon_area(n, r):
    return 0.5 * n * r**2 * np.sin(2 * np.pi / n)


@pytest.mark.parametrize("start, end", [
    ((0.0, 0.0, -10.0), (6.0, 3.0, -12.0)),     # wholly immersed, inclined
    ((1.0, -2.0, -15.0), (9.0, 4.0, 7.0)),      # crossing the waterline
    ((0.0, 0.0, -9.0), (0.0, 0.0, 4.0)),        # vertical, crossing it
])
def test_member_volume_and_waterplane(start, end):
    r, n = 0.8, 12
    m = CircularMember(start, end, r, n_theta=n)
    q = m.panels(0.7)
    vol, s = _closure(q)
    a, b = np.array(start), np.array(end)
    length = np.linalg.norm(b - a)
    u = (b - a) / length
    wet = length if max(a[2], b[2]) <= 0 else length * -min(a[2], b[2]) / abs(b[2] - a[2])
    assert np.ptp(vol) <= 1e-9 * vol.mean()
    assert vol.mean() == pytest.approx(_polygon_area(n, r) * wet, rel=1e-9)
    waterplane = 0.0 if max(a[2], b[2]) <= 0 else _polygon_area(n, r) / abs(u[2])
    np.testing.assert_allclose(s, [0.0, 0.0, -waterplane], atol=1e-9 * max(1.0, waterplane))
    assert q[..., 2].max() <= 1e-12


def test_member_halfspaces_bound_its_panels():
    m = CircularMember((1.0, -2.0, -15.0), (9.0, 4.0, 7.0), 0.8)
    N, d = m.halfspaces(0.5)
    corners = m.panels(0.5).reshape(-1, 3)
    assert np.all(corners @ N.T - d <= 1e-9)
    # every panel lies in one of the faces
    c = panel_centroids(m.panels(0.5))
    assert np.all(np.min(np.abs(c @ N.T - d), axis=1) <= 1e-9)
    assert m.contains(np.array([[5.0, 1.0, -4.0]]))[0] and not m.contains(np.array([[8.0, 3.25, 5.5]]))[0]


def test_dry_member_and_zero_length():
    assert not CircularMember((0, 0, 1.0), (5, 0, 1.0), 0.8).is_immersed()
    assert CircularMember((0, 0, 0.7), (5, 0, 0.7), 0.8).is_immersed()  # its lower side dips below z = 0
    with pytest.raises(GeometryError, match="coincide"):
        CircularMember((1, 2, -3), (1, 2, -3), 0.8).frame()
    with pytest.raises(GeometryError, match=r"braces\[0\].diameter must be a positive length"):
        semisubmersible(12.0, 50.0, 20.0, braces=[((0, 0, -5), (5, 0, -5), 0.0)])
    with pytest.raises(GeometryError, match=r"braces\[1\]: start and end coincide"):
        semisubmersible(12.0, 50.0, 20.0, braces=[((0, 0, -5), (5, 0, -5), 1.0), ((0, 0, -5), (0, 0, -5), 1.0)])


def test_two_crossing_members_unite_closed():
    """Two braces crossing in open water, one ending in a column: closed, less than the parts."""
    col = CircularMember((0.0, 7.0, -12.0), (0.0, 7.0, 1.0), 2.5)
    b1 = CircularMember((-1.0, -8.0, -9.0), (1.0, 8.0, -3.0), 0.8)
    b2 = CircularMember((-8.0, 1.0, -4.0), (8.0, -1.0, -8.0), 0.8)
    q = union_panels([col, b1, b2], 0.8)
    vol, s = _closure(q)
    assert np.ptp(vol) <= 1e-9 * vol.mean()
    parts = [_closure(p.panels(0.8))[0].mean() for p in (col, b1, b2)]
    assert vol.mean() < sum(parts)
    # no panel centre inside another member (a point just inside its polygon's incircle)
    c = panel_centroids(q)
    for m in (col, b1, b2):
        a, b = np.array(m.start), np.array(m.end)
        u = (b - a) / np.linalg.norm(b - a)
        t = (c - a) @ u
        rad = np.linalg.norm(c - a - t[:, None] * u, axis=1)
        inside = (rad < m.radius * np.cos(np.pi / 8) - 1e-6) & (t > 1e-6) & (t < np.linalg.norm(b - a) - 1e-6) \
            & (c[:, 2] < -1e-6)
        assert not inside.any()
    # the column's waterplane only
    np.testing.assert_allclose(s, [0, 0, -_polygon_area(col._n_theta(0.8), 2.5)], atol=1e-8)
