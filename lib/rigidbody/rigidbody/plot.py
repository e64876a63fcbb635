"""matplotlib helpers for the chapters' figures: frames, vectors, the paths of rotating points, animations, convergence plots.

Each function draws on a given Axes (3D, except for convergence plots) and returns what it drew, so chapters stay short.
"""

import base64
import html as html_text
import io
import re

import matplotlib.image
import matplotlib.pyplot as plt
import numpy as np

from ._validate import as_matrices, as_vectors, require_finite, unit_axes
from .exponential import exp3

AXIS_COLORS = ("tab:red", "tab:green", "tab:blue")
STILL_NOTE = "the animation plays in the HTML edition."  # ends the caption of an animation's still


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
    omega_hat = unit_axes(axis)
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
    theme ships Font Awesome and a page must load nothing from the network. The frame slider gets
    a name for screen readers (the buttons have theirs from matplotlib).

    >>> from matplotlib.animation import FuncAnimation
    >>> fig, ax = plt.subplots(figsize=(1, 1), dpi=20)
    >>> anim = FuncAnimation(fig, lambda i: ax.set_xlim(0, i + 1), frames=2)
    >>> html = animation_html(anim, "demo")
    >>> "animdemo" in html, html == animation_html(anim, "demo"), "https://" in html
    (True, True, False)
    >>> 'aria-label="Frame"' in html
    True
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
    return html.replace('type="range" class="anim-slider"', 'type="range" class="anim-slider" aria-label="Frame"', 1)


# one frame of matplotlib's player: frames[i] = "data:image/png;base64,<base64, lines ending in a backslash>"
PLAYER_FRAME = re.compile(r'frames\[(\d+)\] = "data:image/png;base64,([^"]*)"')


def player_frames(html):
    """The frames of the player ``animation_html`` made, as RGBA arrays in playing order.

    >>> from matplotlib.animation import FuncAnimation
    >>> fig, ax = plt.subplots(figsize=(1, 1), dpi=20)
    >>> anim = FuncAnimation(fig, lambda i: ax.set_xlim(0, i + 1), frames=3)
    >>> frames = player_frames(animation_html(anim, "demo"))
    >>> len(frames), frames[0].shape
    (3, (20, 20, 4))
    >>> plt.close(fig)
    """
    found = sorted((int(index), data) for index, data in PLAYER_FRAME.findall(html))
    if not found or [index for index, _ in found] != list(range(len(found))):
        raise ValueError("html must be an animation player made by animation_html (PNG frames); found no frames")
    return [matplotlib.image.imread(io.BytesIO(base64.b64decode(re.sub(r"[\\\s]", "", data))), format="png")
            for _, data in found]


def still_png(frames, chosen, columns=None, gap=8):
    """The frames numbered ``chosen`` (from 0), side by side in rows of ``columns``, as PNG bytes.

    >>> frames = [np.full((2, 3, 4), k / 2) for k in range(3)]
    >>> matplotlib.image.imread(io.BytesIO(still_png(frames, [0, 2], gap=1))).shape
    (2, 7, 4)
    >>> still_png(frames, [3])
    Traceback (most recent call last):
    ...
    ValueError: stills must be frame numbers from 0 to 2 (the animation has 3 frames); got [3]
    """
    chosen = list(chosen)
    if not chosen or any(not isinstance(k, (int, np.integer)) or not 0 <= k < len(frames) for k in chosen):
        raise ValueError(f"stills must be frame numbers from 0 to {len(frames) - 1} "
                         f"(the animation has {len(frames)} frames); got {chosen}")
    columns = columns or len(chosen)
    height, width, depth = frames[0].shape
    rows = -(-len(chosen) // columns)
    sheet = np.ones((rows * height + (rows - 1) * gap, columns * width + (columns - 1) * gap, depth))
    for place, k in enumerate(chosen):
        top, left = (place // columns) * (height + gap), (place % columns) * (width + gap)
        sheet[top:top + height, left:left + width] = frames[k]
    buffer = io.BytesIO()
    matplotlib.image.imsave(buffer, sheet, format="png")
    return buffer.getvalue()


def numbered_list(numbers):
    """'1', '1 and 5', '1, 5 and 10'.

    >>> numbered_list([1]), numbered_list([1, 5]), numbered_list([1, 5, 10])
    ('1', '1 and 5', '1, 5 and 10')
    """
    words = [str(n) for n in numbers]
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]


class AnimationOutput:
    """An animation as a notebook output: the player for the HTML edition, a still for the PDF.

    The output is a MIME bundle: ``text/html`` (the player of ``animation_html``, its image
    described by ``alt`` for screen readers), ``image/png`` (the frames numbered ``stills``, from
    0, in rows of ``columns``), which the PDF and every static view of the notebook show, and
    ``text/plain``, the still's caption, which the PDF prints under it.

    >>> from matplotlib.animation import FuncAnimation
    >>> fig, ax = plt.subplots(figsize=(1, 1), dpi=20)
    >>> anim = FuncAnimation(fig, lambda i: ax.set_xlim(0, i + 1), frames=3)
    >>> html = animation_html(anim, "demo")
    >>> plt.close(fig)
    >>> output = AnimationOutput(html, alt="A growing axis.", stills=[0, 2])
    >>> bundle = output._repr_mimebundle_()
    >>> sorted(bundle), 'alt="A growing axis."' in bundle["text/html"]
    (['image/png', 'text/html', 'text/plain'], True)
    >>> bundle["text/plain"].removesuffix(STILL_NOTE)  # the caption ends with STILL_NOTE
    'A growing axis. Shown: frames 1 and 3 of 3; '
    >>> AnimationOutput(html, alt="A growing axis.", stills=1).text.removesuffix(STILL_NOTE)
    'A growing axis. Shown: frame 2 of 3; '
    >>> AnimationOutput(html, alt=" ")
    Traceback (most recent call last):
    ...
    ValueError: alt must say what the animation shows (a sentence for screen readers); got ' '
    """

    def __init__(self, html, alt, stills=(0,), columns=None):
        if not isinstance(alt, str) or not alt.strip():
            raise ValueError(f"alt must say what the animation shows (a sentence for screen readers); got {alt!r}")
        stills = [stills] if isinstance(stills, (int, np.integer)) else list(stills)
        frames = player_frames(html)
        self.png = still_png(frames, stills, columns)
        self.html = re.sub(r'<img id="(_anim_img\w+)">', lambda img: f'<img id="{img[1]}" alt="{html_text.escape(alt)}">',
                           html, count=1)
        shown = f"frame{'s' if len(stills) > 1 else ''} {numbered_list([k + 1 for k in stills])} of {len(frames)}"
        self.text = f"{alt.strip()} Shown: {shown}; {STILL_NOTE}"

    def _repr_mimebundle_(self, include=None, exclude=None):
        return {"text/html": self.html, "image/png": base64.b64encode(self.png).decode("ascii"), "text/plain": self.text}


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


def draw_convergence(ax, steps, errors, expected_orders, labels, colors=None):
    """Draw each method's error against the step on log-log axes, with a dotted line of the slope
    its order predicts through its error at the smallest step (chapter 5, fig-convergence).

    ``steps`` holds the steps :math:`h` (positive); ``errors``, ``expected_orders`` and ``labels``
    are dicts keyed alike: the errors at those steps (positive), the order :math:`p` of the
    reference line :math:`\\propto h^p`, the legend entry. Returns {key: (measured, reference)}.

    >>> fig, ax = plt.subplots()
    >>> h = np.array([0.1, 0.05, 0.025])
    >>> lines = draw_convergence(ax, h, {"euler": 3 * h}, {"euler": 1}, {"euler": "Euler"})
    >>> np.round(lines["euler"][1].get_ydata(), 6).tolist()  # 0.075 at h = 0.025, slope 1
    [0.3, 0.15, 0.075]
    >>> draw_convergence(ax, h, {"euler": -h}, {"euler": 1}, {"euler": "Euler"})
    Traceback (most recent call last):
    ...
    ValueError: errors['euler'] must be positive (a log-log plot); got its smallest entry -0.1
    >>> plt.close("all")
    """
    steps = np.asarray(steps, dtype=float)
    if steps.ndim != 1 or not (np.isfinite(steps).all() and (steps > 0).all()):
        raise ValueError(f"steps must be a 1-D array of positive steps; got {steps!r}")
    smallest = np.argmin(steps)
    colors = colors or {}
    drawn = {}
    for key, error in errors.items():
        error = np.asarray(error, dtype=float)
        if error.shape != steps.shape:
            raise ValueError(f"errors[{key!r}] must have one entry per step, shape {steps.shape}; got {error.shape}")
        if not (np.isfinite(error).all() and (error > 0).all()):
            raise ValueError(f"errors[{key!r}] must be positive (a log-log plot); got its smallest entry {error.min():.3g}")
        (measured,) = ax.loglog(steps, error, "o-", color=colors.get(key), label=labels[key])
        reference = error[smallest] * (steps / steps[smallest]) ** expected_orders[key]
        (line,) = ax.loglog(steps, reference, ":", color=measured.get_color())
        drawn[key] = (measured, line)
    return drawn
