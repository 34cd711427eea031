# SPDX-License-Identifier: MIT
"""Writing the plot scripts' files into an output folder as pdem writes its
own (docs/output.md): under a new temporary name created exclusively, so a
planted file or symbolic link is never written through, then renamed into
place. Imported by plot_sweep.py and plot_trace.py from their own folder."""
import json
import os
import tempfile


def replace_with(path, write):
    """Calls write(temporary_path) for a new file beside `path`, then renames it to `path`."""
    folder, name = os.path.split(os.path.abspath(path))
    handle, temporary = tempfile.mkstemp(prefix=f".{name}.", dir=folder)
    os.close(handle)
    try:
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(temporary, 0o666 & ~mask)
        write(temporary)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def save_figure(fig, path, **options):
    replace_with(path, lambda temporary: fig.savefig(temporary, format="png", **options))


def save_json(value, path):
    def write(temporary):
        with open(temporary, "w") as handle:
            json.dump(value, handle, indent=1)
    replace_with(path, write)
