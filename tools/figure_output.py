# SPDX-License-Identifier: MIT
"""Shared by the figure scripts: headless matplotlib, atomic PNG writes, input errors."""
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")  # no display on CI or in the simulator's runs


class InputError(Exception):
    """Bad input file: reported as one line on stderr, exit status 2."""


def save_png_atomically(fig, path):
    """Write `fig` to `path` via a temporary file in the same folder, then os.replace, so a
    reader never sees a half-written PNG."""
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-", suffix=".png")
    try:
        with os.fdopen(fd, "wb") as out:
            fig.savefig(out, format="png", dpi=150, bbox_inches="tight")
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def run(main):
    """Call main(); turn an InputError into a message and exit status 2."""
    try:
        main()
    except InputError as error:
        print(f"error: {error}", file=sys.stderr)
        sys.exit(2)
