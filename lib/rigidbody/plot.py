"""matplotlib helpers for the chapters' figures: frames, vectors, the paths of rotating points, animations.

Each function draws on a given 3D Axes and returns what it drew, so chapters stay short.
"""

import re

import matplotlib.pyplot as plt
import numpy as np

from ._validate import as_matrices, as_vectors, require_finite
from .exponential import _unit_axes, exp3

AXIS_COLORS = ("tab:red", "tab:green", "tab:blue")


def axes3d(ax=None, limit=1.2, title=None):
    """A 3D Axes with equal scaling on [-limit, limit]^3 and labelled x, y, z.

    >>> ax = axes3d(limit=2.0)
    >>> ax.get_xlim()
    (np.float64(-2.0), np.float64(2.0))
    >>> plt.close("all")
    """
    if ax is None:
        ax = plt.figure(figsize=(4.5, 4.5)).add_subplot(projection="3d")
    ax.set_xlim(-limit, limit)
    ax.set_ylim(-limit, limit)
    ax.set_zlim(-limit, limit)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    if title:
        ax.set_title(title)
    return ax


def draw_vector(ax, v, origin=(0.0, 0.0, 0.0), color="black", label=None, **style):
    """Draw the arrow from ``origin`` to ``origin + v``; label its tip.

    >>> ax = axes3d()
    >>> arrow = draw_vector(ax, [1, 0, 0], label="v")
    >>> plt.close("all")
    """
    v = _finite(as_vectors(v, "v"), "v")
    origin = _finite(as_vectors(origin, "origin"), "origin")
    arrow = ax.quiver(*origin, *v, color=color, arrow_length_ratio=0.12, **style)
    if label:
        ax.text(*(origin + 1.08 * v), label, color=color)
    return arrow


def _finite(array, name):
    require_finite(array, name)
    return array


def draw_frame(ax, R=None, p=(0.0, 0.0, 0.0), name="s", length=1.0, colors=AXIS_COLORS, **style):
    """Draw the frame {name} with orientation R (columns are its axes; the identity if None) and origin p.

    Axes are labelled x̂_name, ŷ_name, ẑ_name and coloured red, green, blue.

    >>> ax = axes3d()
    >>> arrows = draw_frame(ax, name="b")
    >>> len(arrows)
    3
    >>> plt.close("all")
    """
    R = np.eye(3) if R is None else _finite(as_matrices(R, "R"), "R")
    p = _finite(as_vectors(p, "p"), "p")
    labels = (rf"$\hat{{x}}_{{{name}}}$", rf"$\hat{{y}}_{{{name}}}$", rf"$\hat{{z}}_{{{name}}}$")
    return [
        draw_vector(ax, length * R[:, i], origin=p, color=colors[i], label=labels[i], **style)
        for i in range(3)
    ]


def rotation_path(axis, p0, theta_max=2 * np.pi, n_points=120):
    """Points exp([omega_hat] theta) p0 for theta in [0, theta_max]: the circle p(theta) traces.

    >>> path = rotation_path([0, 0, 1], [1, 0, 0], theta_max=np.pi, n_points=3)
    >>> np.round(path, 12) + 0.0
    array([[ 1.,  0.,  0.],
           [ 0.,  1.,  0.],
           [-1.,  0.,  0.]])
    """
    omega_hat = _unit_axes(axis)
    p0 = _finite(as_vectors(p0, "p0"), "p0")
    thetas = np.linspace(0.0, theta_max, n_points)
    return exp3(omega_hat * thetas[:, None]) @ p0


def draw_rotation_path(ax, axis, p0, theta_max=2 * np.pi, n_points=120, color="tab:purple", **style):
    """Draw the path traced by the tip of p0 rotating about ``axis`` up to ``theta_max``.

    >>> ax = axes3d()
    >>> line = draw_rotation_path(ax, [0, 0, 1], [1, 0, 0])
    >>> plt.close("all")
    """
    path = rotation_path(axis, p0, theta_max, n_points)
    (line,) = ax.plot(path[:, 0], path[:, 1], path[:, 2], color=color, **style)
    return line


def animation_html(animation, name):
    """The animation as self-contained HTML that plays without a kernel (matplotlib's ``to_jshtml``).

    matplotlib names the player's elements with a random id; here it becomes ``name`` (letters,
    digits, underscores), so the same animation always gives the same page. matplotlib also links
    a Font Awesome stylesheet from a CDN for the player's icons; it is dropped, since the book's
    theme ships Font Awesome and a page must load nothing from the network.

    >>> from matplotlib.animation import FuncAnimation
    >>> fig, ax = plt.subplots(figsize=(1, 1), dpi=20)
    >>> anim = FuncAnimation(fig, lambda i: ax.set_xlim(0, i + 1), frames=2)
    >>> html = animation_html(anim, "demo")
    >>> "animdemo" in html, html == animation_html(anim, "demo"), "https://" in html
    (True, True, False)
    >>> plt.close(fig)
    >>> animation_html(anim, "not valid")
    Traceback (most recent call last):
    ...
    ValueError: name must be letters, digits or underscores; got 'not valid'
    """
    if not re.fullmatch(r"[A-Za-z0-9_]+", str(name)):
        raise ValueError(f"name must be letters, digits or underscores; got {name!r}")
    html = animation.to_jshtml(default_mode="loop")
    html = re.sub(r'<link rel="stylesheet"\s+href="https://[^"]*font-awesome[^"]*">', "", html)
    for random_id in set(re.findall(r"_anim_img([0-9a-f]{32})", html)):
        html = html.replace(random_id, name)
    return html


def clear_drawings(ax):
    """Remove every arrow, label and line drawn on ``ax``, keeping its limits and labels: one animation frame.

    >>> ax = axes3d()
    >>> arrows = draw_frame(ax)
    >>> clear_drawings(ax)
    >>> len(ax.collections) + len(ax.texts) + len(ax.lines)
    0
    >>> plt.close("all")
    """
    for artist in list(ax.collections) + list(ax.texts) + list(ax.lines):
        artist.remove()
