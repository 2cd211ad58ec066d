"""The image codec every consumer shares: RGB arrays to and from compressed bytes.

Images travel as bytes; base64 is added only where a text format demands it (a JSON body, a
chat-completions data URL, Foxglove's JSON ``CompressedImage``), with :func:`to_b64`.
"""

from __future__ import annotations

import base64

import cv2
import numpy as np

__all__ = ["ImageDecodeError", "decode_image", "encode_jpeg", "from_b64", "to_b64"]


class ImageDecodeError(ValueError):
    """Bytes that are not an image OpenCV can read."""


def encode_jpeg(rgb: np.ndarray, quality: int = 85) -> bytes:
    """JPEG bytes of an (H, W, 3) uint8 RGB image."""
    ok, buf = cv2.imencode(
        ".jpg", np.ascontiguousarray(rgb[:, :, ::-1]), [cv2.IMWRITE_JPEG_QUALITY, quality]
    )
    if not ok:
        raise ValueError("JPEG encoding failed")
    return buf.tobytes()


def decode_image(data: bytes, *, grayscale: bool = False) -> np.ndarray:
    """An (H, W, 3) RGB (or (H, W) grayscale) array from JPEG/PNG bytes."""
    flag = cv2.IMREAD_GRAYSCALE if grayscale else cv2.IMREAD_COLOR
    img = cv2.imdecode(np.frombuffer(data, np.uint8), flag)
    if img is None:
        raise ImageDecodeError(f"{len(data)} bytes are not a readable image")
    return img if grayscale else np.ascontiguousarray(img[:, :, ::-1])


def to_b64(data: bytes) -> str:
    return base64.b64encode(data).decode()


def from_b64(text: str) -> bytes:
    return base64.b64decode(text)
