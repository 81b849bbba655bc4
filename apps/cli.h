#pragma once
/// The sdmesh command line: argument parsing, calls into the library, printing,
/// and the mapping of errors to exit codes. No meshing logic lives here.
#include <iosfwd>

namespace sdmesh::cli {

/// Success.
inline constexpr int kExitOk = 0;
/// Any other failure: output could not be written, out of memory, internal error.
inline constexpr int kExitFailure = 1;
/// Bad usage or bad input: unknown command or option, missing or malformed value,
/// input that cannot be read or is malformed (InputError, IoError while reading).
inline constexpr int kExitBadInput = 2;
/// Meshing failed (MeshError) or the mesh failed validation.
inline constexpr int kExitMeshFailed = 3;

/// Runs `sdmesh ARGS...` (argv[0] is the program name) and returns the exit code.
/// Normal output goes to out, messages ("sdmesh: error: ...") to err. Catches every
/// exception; no output file is left behind when the exit code is not kExitOk.
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace sdmesh::cli
