// One libFuzzer entry point; SDMESH_FUZZ_TARGET (a compile definition) names the
// target body in fuzz_targets.cpp. A Finding or any other exception escapes and
// aborts, which libFuzzer reports as a crash with the input saved.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string target = SDMESH_FUZZ_TARGET;
  sdmesh::fuzz::run_target(target, std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
