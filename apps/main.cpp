// The sdmesh executable: every command (apps/run.cpp dispatches).
#include <cstdio>
#include <iostream>

#include "apps/cli.h"

int main(int argc, char** argv) {
  sdmesh::cli::restart_with_huge_heap(argv);
  // run() catches everything itself; this guard only covers failures of the
  // streams it prints to.
  try {
    return sdmesh::cli::run(argc, argv, std::cout, std::cerr);
  } catch (...) {
    std::fputs("sdmesh: error: unexpected failure\n", stderr);
    return sdmesh::cli::kExitFailure;
  }
}
