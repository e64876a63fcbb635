"""The checkout of the book that the authoring tools read and write."""

from pathlib import Path

#: The repository root (lib/grading/grading/authoring/ -> the root).
REPO = Path(__file__).resolve().parents[4]


def exercises_dir():
    return REPO / "exercises"
