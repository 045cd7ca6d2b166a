"""Regenerate the bundled synthetic WOMD files in networks/womd/ (deterministic: same bytes every run).

    python scripts/make_synthetic_womd.py [folder]

Writes four_way.tfrecord, highway_merge.tfrecord and t_junction.tfrecord (one scenario each) and
mixed.tfrecord (all three, in that order).
"""

import os
import sys
from pathlib import Path

from converters.womd.synthetic import write_bundled

ROOT = Path(__file__).resolve().parents[1]

if __name__ == "__main__":
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "networks" / "womd"
    for path in write_bundled(folder):
        print(f"{path}: {os.path.getsize(path):,} bytes")
