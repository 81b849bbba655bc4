"""`python3 -m sdmesh ARGS...`: runs the sdmesh command line with ARGS, in this
process (exec), so that its output and exit code are the CLI's own."""

import os
import sys

from ._cli import cli_path


def main():
    """Replaces this process with the sdmesh CLI given sys.argv[1:]."""
    path = cli_path()
    if not os.access(path, os.X_OK):
        sys.stderr.write(f"sdmesh: error: the sdmesh command line is not at {path}\n")
        return 1
    sys.stdout.flush()
    sys.stderr.flush()
    os.execv(path, [path] + sys.argv[1:])
    return 1  # not reached


if __name__ == "__main__":
    sys.exit(main())
