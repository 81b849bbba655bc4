"""The errors sdmesh raises: the C++ library's typed errors (include/sdmesh/error.h)
as Python exceptions, with the facts they carry as attributes."""

__all__ = ["Error", "InputError", "IoError", "MeshError", "Cancelled"]


class Error(Exception):
    """Base of every error sdmesh raises; str(e) is the library's full message."""


class InputError(Error):
    """The input (a file or an in-memory model) is malformed or geometrically invalid.

    Attributes: ``file`` (empty for in-memory models), ``line`` (1-based, 0 when
    unknown), ``byte_offset`` (binary inputs, -1 when unknown) and ``problem`` (the
    message without file and line)."""

    def __init__(self, message, file="", line=0, byte_offset=-1, problem=""):
        """An InputError with the message and the facts it names."""
        super().__init__(message)
        self.file = file
        self.line = line
        self.byte_offset = byte_offset
        self.problem = problem or message


class IoError(Error):
    """A file could not be opened, read or written; ``file`` names it."""

    def __init__(self, message, file=""):
        """An IoError with the message and the file it concerns."""
        super().__init__(message)
        self.file = file


class MeshError(Error):
    """The mesher could not finish a patch: ``patch`` is its 0-based index,
    ``front`` the directed front segments left (pairs of point indices; empty when
    the failure was not a stuck front)."""

    def __init__(self, message, patch=-1, front=()):
        """A MeshError with the message, the patch and what is left of its front."""
        super().__init__(message)
        self.patch = patch
        self.front = list(front)


class Cancelled(Error):
    """mesh() stopped because its progress callback returned False."""
