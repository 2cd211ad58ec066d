"""The ChArUco calibration board: one definition for the hand-eye calibration that detects it
(``hardware.hand_eye``) and the simulator that renders it in a gripper (``SceneReset``'s
``calibration_board``).

5 x 7 squares of 30 mm with 22 mm markers from ``DICT_5X5_100`` (a 15 x 21 cm board). In the
gripper it is mounted beside the fingers, facing back along the approach (``MOUNT_*``, in the
arm's ``link6`` frame), so a camera behind and above the arm sees it past the gripper.
"""

from __future__ import annotations

import tempfile
from functools import cache
from pathlib import Path

import cv2
import numpy as np

__all__ = [
    "BOARD",
    "BOARD_SIZE_M",
    "MOUNT_POS_M",
    "MOUNT_QUAT",
    "board_image",
    "board_png",
]

SQUARES = (5, 7)  # columns, rows
SQUARE_M = 0.03
MARKER_M = 0.022
BOARD = cv2.aruco.CharucoBoard(
    SQUARES, SQUARE_M, MARKER_M, cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_5X5_100)
)
BOARD_SIZE_M = (SQUARES[0] * SQUARE_M, SQUARES[1] * SQUARE_M)
MOUNT_POS_M = (-0.13, 0.0, 0.14)  # the board's centre in link6 (beside the fingers)
MOUNT_QUAT = (0.0, 1.0, 0.0, 0.0)  # its face toward -z of link6 (back along the approach)


def board_image(px_per_m: float = 4000.0) -> np.ndarray:
    """The board as a greyscale image (``px_per_m``: 4000 is about 100 dpi)."""
    size = (round(BOARD_SIZE_M[0] * px_per_m), round(BOARD_SIZE_M[1] * px_per_m))
    return np.asarray(BOARD.generateImage(size, marginSize=0))


@cache
def board_png() -> Path:
    """The board image as a PNG file (what a scene's texture is read from)."""
    path = Path(tempfile.gettempdir()) / "zero2skill-charuco-5x7.png"
    cv2.imwrite(str(path), board_image())
    return path
