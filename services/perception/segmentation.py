"""Segmentation by text prompt: the embedded vocabulary backend and the HTTP plug-in.

Both return :class:`Segment` lists sorted best first; the service keeps the highest-scoring one
as the binary mask. The embedded backend knows objects only through the phrases in its
vocabulary, so a name it does not know returns nothing, which is what makes re-prompting
("the carambola is the yellow star fruit") a real correction.

HTTP wire format (SAM-style endpoint)::

    POST <url>  {"image_png_b64": "<PNG of the RGB frame>", "text_prompt": "banana"}
    200         {"detections": [{"label": "banana", "score": 0.91, "mask_png_b64": "<PNG>"}]}

Errors::

    SegmentationError             the backend could not answer (HTTP error, bad reply)
"""

from __future__ import annotations

import base64
import re
from dataclasses import dataclass
from typing import Protocol

import cv2
import httpx
import numpy as np

__all__ = [
    "HttpSegmenter",
    "Segment",
    "SegmentationError",
    "Segmenter",
    "VocabularySegmenter",
    "match_prompt",
]

_ARTICLES = {"the", "a", "an", "some", "that", "this"}
MIN_MASK_PIXELS = 20


class SegmentationError(Exception):
    pass


@dataclass(frozen=True, slots=True)
class Segment:
    label: str
    score: float
    mask: np.ndarray  # bool (H, W)

    @property
    def bbox(self) -> tuple[int, int, int, int]:
        ys, xs = np.nonzero(self.mask)
        return int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1


class Segmenter(Protocol):
    async def segment(self, rgb: np.ndarray, prompt: str) -> list[Segment]: ...


def _tokens(text: str) -> list[str]:
    return [t for t in re.findall(r"[a-z0-9]+", text.lower()) if t not in _ARTICLES]


def match_prompt(prompt: str, vocabulary: dict[str, list[str]]) -> list[tuple[str, float]]:
    """Objects the prompt may name, with a score: exact phrase 0.95, phrase contained as whole
    words 0.8, else token overlap (Jaccard >= 0.5) 0.5..0.8. Best first."""
    p = _tokens(prompt)
    ps = " ".join(p)
    out: list[tuple[str, float]] = []
    for name, phrases in vocabulary.items():
        best = 0.0
        for phrase in phrases:
            t = _tokens(phrase)
            ts = " ".join(t)
            if not t:
                continue
            if ts == ps:
                score = 0.95
            elif f" {ts} " in f" {ps} ":
                score = 0.8
            else:
                a, b = set(p), set(t)
                jac = len(a & b) / len(a | b) if a | b else 0.0
                score = 0.5 + 0.3 * jac if jac >= 0.5 else 0.0
            best = max(best, score)
        if best > 0:
            out.append((name, best))
    return sorted(out, key=lambda x: -x[1])


class VocabularySegmenter:
    """Embedded backend: the renderer's object ids plus a prompt vocabulary.

    ``labels`` maps segmentation ids to object names and ``vocabulary`` object names to the
    phrases known for them; both come from the sim for the current scene, with its gaps.
    """

    def __init__(self) -> None:
        self.seg: np.ndarray | None = None
        self.labels: dict[int, str] = {}
        self.vocabulary: dict[str, list[str]] = {}

    def update(self, seg: np.ndarray, labels: dict[int, str], vocab: dict[str, list[str]]) -> None:
        self.seg, self.labels, self.vocabulary = seg, labels, vocab

    async def segment(self, rgb: np.ndarray, prompt: str) -> list[Segment]:
        if self.seg is None:
            raise SegmentationError("no segmentation image yet")
        ids = {name: i for i, name in self.labels.items()}
        out = []
        for name, score in match_prompt(prompt, self.vocabulary):
            if name not in ids:
                continue
            mask = self.seg == ids[name]
            if int(mask.sum()) >= MIN_MASK_PIXELS:
                out.append(Segment(label=name, score=score, mask=mask))
        return out


def _png_b64(image: np.ndarray) -> str:
    ok, buf = cv2.imencode(".png", image)
    if not ok:
        raise SegmentationError("PNG encoding failed")
    return base64.b64encode(buf.tobytes()).decode()


class HttpSegmenter:
    """Plug-in backend: a SAM-style HTTP segmentation endpoint (wire format in the docstring)."""

    def __init__(self, url: str, timeout_s: float = 10.0, api_key: str | None = None) -> None:
        headers = {"Authorization": f"Bearer {api_key}"} if api_key else {}
        self.url = url
        self._client = httpx.AsyncClient(timeout=timeout_s, headers=headers)

    async def segment(self, rgb: np.ndarray, prompt: str) -> list[Segment]:
        body = {"image_png_b64": _png_b64(rgb[:, :, ::-1]), "text_prompt": prompt}
        try:
            resp = await self._client.post(self.url, json=body)
            resp.raise_for_status()
            detections = resp.json()["detections"]
        except (httpx.HTTPError, KeyError, ValueError, TypeError) as exc:
            raise SegmentationError(f"segmentation endpoint {self.url}: {exc}") from exc
        out = []
        for d in detections:
            try:
                raw = np.frombuffer(base64.b64decode(d["mask_png_b64"]), np.uint8)
                mask = cv2.imdecode(raw, cv2.IMREAD_GRAYSCALE)
                if mask is None or mask.shape != rgb.shape[:2]:
                    raise ValueError("mask is not a PNG of the frame's size")
                seg = Segment(
                    label=str(d.get("label", prompt)), score=float(d["score"]), mask=mask > 0
                )
            except (KeyError, ValueError, TypeError) as exc:
                raise SegmentationError(f"bad detection from {self.url}: {exc}") from exc
            if int(seg.mask.sum()) >= MIN_MASK_PIXELS:
                out.append(seg)
        return sorted(out, key=lambda s: -s.score)

    async def aclose(self) -> None:
        await self._client.aclose()
