"""Frames to a file: .png (one frame), .gif (Pillow), .mp4 (ffmpeg from imageio-ffmpeg, or one on PATH).

Written to a temporary name beside the target and renamed (`converters.files.replace_file`), so a failed write
leaves nothing half-written.
"""

from __future__ import annotations

import shutil
import subprocess
from collections.abc import Iterable
from pathlib import Path

import numpy as np
from PIL import Image

from converters.files import claim_folder, replace_file

FORMATS = (".png", ".gif", ".mp4")


def check_output(path: Path) -> None:
    """Whether the picture ``path`` can be written, before anything is drawn: its format, ffmpeg for .mp4, its
    folder (made here; a file where a folder must be: `OutputError`, one line)."""
    if path.suffix.lower() not in FORMATS:
        raise ValueError(f"{path}: the picture's name must end in {', '.join(FORMATS)}")
    if path.suffix.lower() == ".mp4":
        _ffmpeg(path)
    if not path.parent.is_dir():
        claim_folder(path.parent, "scorp render")


def _ffmpeg(path: Path) -> str:
    try:
        import imageio_ffmpeg

        return imageio_ffmpeg.get_ffmpeg_exe()
    except ImportError:
        found = shutil.which("ffmpeg")
        if found is None:
            raise ValueError(f"{path}: writing .mp4 needs ffmpeg (pip install imageio-ffmpeg); "
                             "or ask for a .gif") from None
        return found


def write_frames(path: Path, frames: Iterable[np.ndarray], fps: float) -> int:
    """(H, W, 3) uint8 frames → ``path``; a .png takes the first frame. Returns the frames written."""
    path = Path(path)
    check_output(path)
    suffix = path.suffix.lower()
    count = 0

    def write(tmp: Path) -> None:
        nonlocal count
        if suffix == ".png":
            Image.fromarray(next(iter(frames))).save(tmp)
            count = 1
        elif suffix == ".gif":
            images = [Image.fromarray(f).quantize(colors=128, method=Image.Quantize.MEDIANCUT) for f in frames]
            count = len(images)
            images[0].save(tmp, save_all=True, append_images=images[1:], duration=round(1000 / fps), loop=0,
                           optimize=False)
        else:
            count = _write_mp4(tmp, frames, fps, _ffmpeg(path))

    replace_file(path, write)
    return count


def _write_mp4(tmp: Path, frames: Iterable[np.ndarray], fps: float, ffmpeg: str) -> int:
    process = None
    count = 0
    try:
        for frame in frames:
            h, w = frame.shape[0] // 2 * 2, frame.shape[1] // 2 * 2  # yuv420p needs even sizes
            if process is None:
                process = subprocess.Popen(
                    [ffmpeg, "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{w}x{h}",
                     "-r", f"{fps:g}", "-i", "-", "-an", "-vcodec", "libx264", "-pix_fmt", "yuv420p", str(tmp)],
                    stdin=subprocess.PIPE, stderr=subprocess.PIPE)
            process.stdin.write(np.ascontiguousarray(frame[:h, :w]).tobytes())
            count += 1
    finally:
        if process is not None:
            _, err = process.communicate()
            if process.returncode:
                raise ValueError(f"{tmp}: ffmpeg failed: {err.decode(errors='replace').strip().splitlines()[-1:]}")
    return count
