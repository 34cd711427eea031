# SPDX-License-Identifier: MIT
"""pdem: a discrete element kernel for granular dampers, and the paper's damper.

The kernel's System with NumPy arrays, the driver's run, sweep, resonance
search, collision, trace and regression check, and the reference models, as
functions that return dictionaries (the JSON documents of pdem's CLI). A
scene is a TOML file, or the name of an installed one ("paper-optimum",
"paper-empty", ...: pdem.scenes() lists them). The guide: docs/library.md.
"""
import os as _os

from ._pdem import (UnstableError, System, box_walls, check, collide, model,  # noqa: F401
                    resonance, run, sweep, trace, __version__)
from . import _pdem

_here = _os.path.dirname(_os.path.abspath(__file__))
# The scenes by name: in the package (pip install), else under the prefix a
# CMake install put the package in (PREFIX/lib/pythonX.Y/dist-packages/pdem).
# The prefix is the nearest folder above the package's that holds
# share/pdem/scenes (lib/python3.X/dist-packages, or lib/x86_64-linux-gnu/...).
_folders = [_os.path.join(_here, "scenes")]
if _os.path.basename(_os.path.dirname(_here)).endswith("-packages"):
    _above = _os.path.dirname(_here)
    while _os.path.dirname(_above) != _above:
        _above = _os.path.dirname(_above)
        if _os.path.isdir(_os.path.join(_above, "share", "pdem", "scenes")):
            _folders.append(_os.path.join(_above, "share", "pdem", "scenes"))
            break
_pdem._set_scene_folders(_folders)


def scenes():
    """The installed scenes' names, which every scene argument takes."""
    return _pdem._scene_names()


__all__ = ["UnstableError", "System", "box_walls", "check", "collide", "model", "resonance", "run", "scenes",
           "sweep", "trace", "__version__"]
