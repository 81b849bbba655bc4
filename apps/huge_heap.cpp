// The executable's heap on transparent huge pages (apps/cli.h: restart_with_huge_heap).
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#if defined(__linux__)
#include <sys/auxv.h>
#include <unistd.h>
#endif

#include "apps/cli.h"

namespace sdmesh::cli {
namespace {

constexpr const char* kTunable = "glibc.malloc.hugetlb";

// Built with a sanitizer, whose allocator ignores glibc's tunables.
constexpr bool kSanitized =
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
    true;
#else
    false;
#endif
#else
    false;
#endif

}  // namespace

bool heap_on_huge_pages() {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (!tunables) return false;
  const char* at = std::strstr(tunables, kTunable);
  if (!at || at[std::strlen(kTunable)] != '=') return false;
  // glibc's values: 0 off, 1 transparent huge pages, 2 reserved ones; another is ignored.
  const char* value = at + std::strlen(kTunable) + 1;
  return (value[0] == '1' || value[0] == '2') && (value[1] == '\0' || value[1] == ':');
}

void restart_with_huge_heap(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
  if (kSanitized || !argv || !argv[0]) return;
  // Set-user-ID and the like: glibc would drop the variable, and we would restart
  // again and again.
  if (getauxval(AT_SECURE) != 0) return;
  const char* given = std::getenv("GLIBC_TUNABLES");
  if (given && std::strstr(given, kTunable)) return;  // the caller decided (=0 keeps it off)
  const char* preload = std::getenv("LD_PRELOAD");
  if (preload && std::strstr(preload, "vgpreload")) return;  // under valgrind: stay in it
  // Only where huge pages are given on request: "always" backs the heap with them
  // already, "never" not at all.
  std::ifstream mode_file("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode;
  if (!std::getline(mode_file, mode) || mode.find("[madvise]") == std::string::npos) return;
  const std::string before = given ? given : "";
  const std::string value = (before.empty() ? "" : before + ":") + kTunable + "=1";
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Not restarted (no /proc, the file replaced meanwhile): go on as started.
  if (given) setenv("GLIBC_TUNABLES", before.c_str(), 1);
  else unsetenv("GLIBC_TUNABLES");
#else
  (void)argv;
#endif
}

}  // namespace sdmesh::cli
