#pragma once
/// sdmesh's version.
namespace sdmesh {
/// The library version, "major.minor.patch".
inline constexpr const char* kVersion = "0.1.0";
}  // namespace sdmesh
