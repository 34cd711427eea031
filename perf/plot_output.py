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
        # A file's mode as pdem gives it: that of the file replaced, else what the user's umask allows.
        mode = None
        if os.path.isfile(path) and not os.path.islink(path):
            mode = os.stat(path).st_mode & 0o7777
        if mode is None:
            mask = os.umask(0)
            os.umask(mask)
            mode = 0o666 & ~mask
        os.chmod(temporary, mode)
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
