// The CLI's progress bar (apps/progress_bar.h): its line and estimate, and under a
// pseudo-terminal every stage of `sdmesh mesh` moving through values between 0%
// and 100%, in order, never back.
#include <catch2/catch.hpp>

#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <map>
#include <string>
#include <vector>

#include <sdmesh/generate.h>
#include <sdmesh/io.h>

#include "apps/progress_bar.h"
#include "temp_dir.h"

#ifndef SDMESH_CLI_PATH
#error "SDMESH_CLI_PATH must name the sdmesh binary"
#endif

using namespace sdmesh;

TEST_CASE("progress_line: stage, share, note, seconds, the estimate left", "[cli][progress]") {
  using cli::progress_line;
  CHECK(progress_line("reading", 0, "", 0, 0) ==
        "sdmesh: reading [>                       ]   0%  0.0 s (0.0 s in all)");
  CHECK(progress_line("meshing", 0.5, "3/8 patches", 2, 5) ==
        "sdmesh: meshing [============>           ]  50%  3/8 patches  2.0 s, about 2.0 s left (5.0 s in all)");
  CHECK(progress_line("writing", 1.5, "", 12.25, 40) ==
        "sdmesh: writing [========================] 100%  12 s (40 s in all)");
  // No estimate before half a second, before 2%, or once done.
  CHECK(cli::seconds_left(0.4, 0.5) < 0);
  CHECK(cli::seconds_left(10, 0.01) < 0);
  CHECK(cli::seconds_left(10, 1) < 0);
  CHECK(cli::seconds_left(3, 0.25) == Approx(9));
}

namespace {

// Runs the CLI on a pseudo-terminal (stderr a terminal, 200 columns) and returns
// everything it wrote there, and its exit status.
std::string run_on_pty(const std::vector<std::string>& args, int& status) {
  winsize ws{};
  ws.ws_col = 200;
  ws.ws_row = 40;
  int master = -1;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, &ws);
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::vector<char*> argv;
    std::vector<std::string> copy = args;
    argv.push_back(const_cast<char*>(SDMESH_CLI_PATH));
    for (std::string& a : copy) argv.push_back(&a[0]);
    argv.push_back(nullptr);
    ::execv(SDMESH_CLI_PATH, argv.data());
    ::_exit(127);
  }
  std::string out;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(master, buf, sizeof buf);
    if (n > 0) {
      out.append(buf, static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;  // EIO: the child closed the terminal
    }
  }
  ::close(master);
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  return out;
}

}  // namespace

TEST_CASE("sdmesh mesh on a terminal: every stage's bar moves, in order, never back", "[cli][progress]") {
  test::TempDir dir("bar");
  // 8 patches (the meshing bar moves at each), about 3e4 points: 2 MB to read,
  // 6e4 triangles to validate and write.
  write_mpc(dir.at("t.mpc"), generate_torus(0.05));
  int status = 0;
  const std::string out = run_on_pty({"mesh", dir.at("t.mpc"), "-o", dir.at("t.ply"), "--threads", "2"}, status);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  // Each draw is "\r\033[K" and the line.
  std::vector<std::string> order;
  std::map<std::string, std::vector<int>> percents;
  std::size_t at = 0;
  const std::string draw = "\r\033[Ksdmesh: ";
  while ((at = out.find(draw, at)) != std::string::npos) {
    at += draw.size();
    const std::size_t bracket = out.find(" [", at), close = out.find("] ", at);
    REQUIRE(bracket != std::string::npos);
    REQUIRE(close != std::string::npos);
    const std::string stage = out.substr(at, bracket - at);
    const int pct = std::stoi(out.substr(close + 2, 4));
    if (order.empty() || order.back() != stage) order.push_back(stage);
    percents[stage].push_back(pct);
    const std::size_t end = out.find('\r', at);
    const std::string line = out.substr(at, end == std::string::npos ? std::string::npos : end - at);
    CAPTURE(line);
    CHECK(line.find(" s in all)") != std::string::npos);
  }
  CAPTURE(out.size(), order.size());
  CHECK(order == std::vector<std::string>{"reading", "meshing", "validating", "writing"});
  for (const auto& [stage, p] : percents) {
    CAPTURE(stage, p.size());
    CHECK(p.front() == 0);
    for (std::size_t i = 1; i < p.size(); ++i) CHECK(p[i] >= p[i - 1]);
    CHECK(std::any_of(p.begin(), p.end(), [](int v) { return v > 0 && v < 100; }));
  }
  // The bar is cleared before the summary line.
  CHECK(out.find("\r\033[K" + dir.at("t.mpc") + ": ") != std::string::npos);
}
