"""What the plotting scripts share: matplotlib on the Agg backend, bad-input errors, reading a report's
JSON, and atomic PNG writes.

Used by plot_validation.py, plot_diagnosis.py and plot_study.py."""
import json, os, sys, tempfile

EXIT_BAD_INPUT = 2


class BadInput(Exception):
    """A report file that cannot be used: the message starts with the file."""


def pyplot(prog):
    """matplotlib.pyplot on the Agg backend (PNG files, no display); exits naming `prog` without matplotlib."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit(f"{prog}: needs matplotlib (try /usr/bin/python3 scripts/{prog})")
    return plt


def fail(prog, message):
    print(f"{prog}: {message}", file=sys.stderr)
    sys.exit(EXIT_BAD_INPUT)


def is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def read_json_object(path, missing_hint):
    """The JSON object in `path`; BadInput naming the file (and `missing_hint` when it is absent)."""
    try:
        with open(path, encoding="utf-8") as f:
            value = json.load(f)
    except FileNotFoundError:
        raise BadInput(f"{path}: missing ({missing_hint})")
    except (OSError, UnicodeDecodeError) as e:
        raise BadInput(f"{path}: cannot be read: {e}")
    except json.JSONDecodeError as e:
        raise BadInput(f"{path}: line {e.lineno} column {e.colno}: not valid JSON: {e.msg}")
    if not isinstance(value, dict):
        raise BadInput(f"{path}: expected an object at the top level")
    return value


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
