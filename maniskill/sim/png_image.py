"""Writing an RGB image as a PNG file with the standard library (zlib), atomically."""

import struct
import zlib
from pathlib import Path

import numpy as np

from maniskill.artifacts.atomic_write import write_atomic_bytes


def _chunk(kind: bytes, payload: bytes) -> bytes:
    crc = zlib.crc32(kind + payload) & 0xFFFFFFFF
    return struct.pack(">I", len(payload)) + kind + payload + struct.pack(">I", crc)


def png_bytes(rgb: np.ndarray) -> bytes:
    """The PNG encoding of an H x W x 3 uint8 image.

    Raises:
        ValueError: the array is not H x W x 3 of uint8.
    """
    if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
        raise ValueError(f"expected an H x W x 3 uint8 image, got {rgb.shape} {rgb.dtype}")
    height, width, _ = rgb.shape
    rows = np.concatenate([np.zeros((height, 1), np.uint8), rgb.reshape(height, -1)], axis=1)
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header)
            + _chunk(b"IDAT", zlib.compress(rows.tobytes(), 9)) + _chunk(b"IEND", b""))


def write_png(path: Path, rgb: np.ndarray) -> None:
    """Writes `rgb` (H x W x 3 uint8) to `path` atomically (see `write_atomic_bytes`).

    Raises:
        ValueError: as `png_bytes`.
        OSError: the folder cannot be written.
    """
    write_atomic_bytes(path, png_bytes(rgb))
