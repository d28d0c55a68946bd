"""What the plotting scripts share: bad-input errors and atomic PNG writes.

Used by plot_validation.py and plot_diagnosis.py (matplotlib with the Agg backend is set up by them)."""
import os, sys, tempfile

EXIT_BAD_INPUT = 2


class BadInput(Exception):
    """A report file that cannot be used: the message starts with the file."""


def fail(prog, message):
    print(f"{prog}: {message}", file=sys.stderr)
    sys.exit(EXIT_BAD_INPUT)


def is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def save_atomically(fig, path, dpi):
    """Writes the figure as PNG to a temporary file beside `path`, then renames it; closes the figure."""
    import matplotlib.pyplot as plt
    directory, name = os.path.split(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=".tmp", dir=directory or ".")
    try:
        with os.fdopen(fd, "wb") as f:
            fig.savefig(f, format="png", dpi=dpi)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    finally:
        plt.close(fig)
    print(path, flush=True)
