"""Grounded keypoints drawn on a camera view: projected with the view's calibration, a
marker, the label and the normal's direction (a 30 mm stroke) over the image.

A keypoint is projected wherever it is (no depth test: one behind an object is drawn
over it); one at or behind the camera, or outside the image, is not drawn and is listed
as such, in the picture's bottom line and in `KeypointPicture.hidden`. Drawn on a bare
Agg `Figure` (no pyplot, no display) into PNG bytes; the caller writes them.
"""

import io
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from enum import StrEnum
from typing import TYPE_CHECKING

import numpy as np

from maniskill.compile.grounded_step import GroundedKeypoint, GroundedStep
from maniskill.perception.observation import CameraCalibration, View

if TYPE_CHECKING:
    from matplotlib.axes import Axes

#: RGB (0..1) of each keypoint label, by the label's first appearance (matplotlib's tab10).
_PALETTE = ((0.122, 0.467, 0.706), (1.0, 0.498, 0.055), (0.173, 0.627, 0.173),
            (0.839, 0.153, 0.157), (0.58, 0.404, 0.741), (0.549, 0.337, 0.294),
            (0.89, 0.467, 0.761), (0.498, 0.498, 0.498), (0.737, 0.741, 0.133),
            (0.09, 0.745, 0.812))
#: The normal's stroke in the picture [m] (as the GLB's arrows).
NORMAL_LENGTH = 0.03
_DPI = 100

RGB = tuple[float, float, float]


class Visibility(StrEnum):
    """Where a keypoint falls in a view."""

    shown = "shown"
    behind = "behind the camera"
    outside = "outside the image"


@dataclass(frozen=True)
class ProjectedKeypoint:
    """A keypoint in a view: its label, its pixel (u, v) [px] (None behind the camera),
    where it falls, and the pixel its normal's 30 mm stroke ends at (None: no normal, or
    the end is behind the camera)."""

    label: str
    pixel: tuple[float, float] | None
    visibility: Visibility
    normal_end: tuple[float, float] | None = None


@dataclass(frozen=True, eq=False)
class KeypointPicture:
    """One view of one step with its keypoints drawn: PNG bytes, and the keypoints that
    were not drawn (behind the camera or outside the image)."""

    view: str
    step: int
    png: bytes
    hidden: tuple[ProjectedKeypoint, ...]


def label_colours(labels: Iterable[str]) -> dict[str, RGB]:
    """A colour (RGB, 0..1) per distinct label, in the order they first appear; the GLB
    and the pictures use the same ones."""
    colours: dict[str, RGB] = {}
    for label in labels:
        if label not in colours:
            colours[label] = _PALETTE[len(colours) % len(_PALETTE)]
    return colours


def _pixel(calibration: CameraCalibration, point: np.ndarray) -> tuple[float, float] | None:
    u, v = calibration.project(point)[0]
    return None if np.isnan(u) else (float(u), float(v))


def project_keypoints(calibration: CameraCalibration,
                      keypoints: Sequence[GroundedKeypoint]) -> tuple[ProjectedKeypoint, ...]:
    """Each keypoint's pixel in the camera of `calibration` (pixel centres at integers, so
    the image spans -0.5 .. width - 0.5 across) and whether it is shown."""
    projected = []
    for keypoint in keypoints:
        pixel = _pixel(calibration, keypoint.position)
        if pixel is None:
            visibility = Visibility.behind
        elif (-0.5 <= pixel[0] < calibration.width - 0.5
              and -0.5 <= pixel[1] < calibration.height - 0.5):
            visibility = Visibility.shown
        else:
            visibility = Visibility.outside
        end = None
        if keypoint.normal is not None and visibility is Visibility.shown:
            end = _pixel(calibration, keypoint.position + NORMAL_LENGTH * keypoint.normal)
        projected.append(ProjectedKeypoint(keypoint.label, pixel, visibility, end))
    return tuple(projected)


def _label_offset(pixel: tuple[float, float], centre: np.ndarray, label: str, font: float,
                  width: int) -> tuple[float, float]:
    """Where the label goes [pt from the pixel, y up]: away from the step's other keypoints
    (up-right when alone), turned back from the image's left or right border."""
    away = np.array(pixel) - centre
    norm = float(np.linalg.norm(away))
    direction = away / norm if norm > 1.0 else np.array([0.7, -0.7])
    dx, dy = float(12.0 * direction[0]), float(-12.0 * direction[1])
    reach = (abs(dx) + 0.65 * font * len(label)) * _DPI / 72.0  # [px], roughly
    if (dx >= 0 and pixel[0] + reach > width) or (dx < 0 and pixel[0] - reach < 0):
        dx = -dx
    return dx, dy


def _draw_keypoints(axes: "Axes", shown: Sequence[ProjectedKeypoint],
                    colours: Mapping[str, RGB], font: float, width: int) -> None:
    centre = np.mean([p.pixel for p in shown if p.pixel is not None], axis=0)
    for point in shown:
        assert point.pixel is not None
        colour = colours.get(point.label, _PALETTE[0])
        if point.normal_end is not None:
            axes.annotate("", point.normal_end, point.pixel, arrowprops={
                "arrowstyle": "-|>", "color": colour, "lw": 2.0,
                "shrinkA": 0.0, "shrinkB": 0.0})
        axes.plot(*point.pixel, "o", markersize=font * 0.9, markerfacecolor=colour,
                  markeredgecolor="white", markeredgewidth=1.5)
        anchor = point.normal_end or point.pixel  # beyond the arrow, not over it
        dx, dy = _label_offset(anchor, centre, point.label, font, width)
        axes.annotate(point.label, anchor, xytext=(dx, dy), textcoords="offset points",
                      color="white", fontsize=font, fontweight="bold",
                      ha="left" if dx >= 0 else "right", va="bottom" if dy >= 0 else "top",
                      bbox={"boxstyle": "round,pad=0.25", "facecolor": colour,
                            "edgecolor": "white", "alpha": 0.9})


def draw_keypoints(view: View, step: GroundedStep, colours: Mapping[str, RGB]
                   ) -> KeypointPicture:
    """`view`'s image with `step`'s keypoints drawn (see the module docstring), its title
    the view and step at the top and the keypoints not drawn at the bottom."""
    from matplotlib import patheffects
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    calibration = view.calibration
    width, height = calibration.width, calibration.height
    projected = project_keypoints(calibration, step.keypoints)
    shown = [p for p in projected if p.visibility is Visibility.shown]
    hidden = tuple(p for p in projected if p.visibility is not Visibility.shown)
    figure = Figure(figsize=(width / _DPI, height / _DPI), dpi=_DPI)
    FigureCanvasAgg(figure)
    axes = figure.add_axes((0.0, 0.0, 1.0, 1.0))
    axes.imshow(np.asarray(view.rgb), interpolation="nearest")
    axes.set_xlim(-0.5, width - 0.5)
    axes.set_ylim(height - 0.5, -0.5)
    axes.set_axis_off()
    font = max(7.0, height / 60.0)
    if shown:
        _draw_keypoints(axes, shown, colours, font, width)
    outline = [patheffects.withStroke(linewidth=2.5, foreground="black")]
    mode = f" ({step.mode})" if step.mode else ""
    axes.text(0.01, 0.99, f"{view.name}: step {step.index} {step.skill}{mode}",
              transform=axes.transAxes, color="white", fontsize=font, va="top",
              path_effects=outline)
    if hidden:
        axes.text(0.01, 0.01, "not drawn: " + ", ".join(
            f"{p.label} ({p.visibility})" for p in hidden), transform=axes.transAxes,
            color="white", fontsize=font, va="bottom", path_effects=outline)
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=_DPI)
    return KeypointPicture(view.name, step.index, buffer.getvalue(), hidden)
