// MPI over plain byte buffers (distributed/comm.h): sizes first, then the bytes in
// pieces MPI's int counts can hold; every wait a polling loop with short sleeps.
#include "distributed/comm.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <thread>
#include <vector>

#include <mpi.h>

namespace sdmesh::distributed {
namespace {

constexpr std::size_t kPiece = std::size_t{1} << 30;  // below INT_MAX

// Waits for the request, sleeping between tests once it has not come at once.
void wait(MPI_Request& request, MPI_Status* status) {
  int done = 0;
  for (int spins = 0;; ++spins) {
    MPI_Test(&request, &done, status ? status : MPI_STATUS_IGNORE);
    if (done) return;
    if (spins > 100) std::this_thread::sleep_for(std::chrono::microseconds(spins > 1000 ? 2000 : 100));
  }
}

}  // namespace

Session::Session(int& argc, char**& argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
}

Session::~Session() { MPI_Finalize(); }

int rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int n_ranks() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

std::string host_name() {
  char name[MPI_MAX_PROCESSOR_NAME];
  int length = 0;
  MPI_Get_processor_name(name, &length);
  return std::string(name, static_cast<std::size_t>(length));
}

void send(int to, Tag tag, const Bytes& bytes) {
  std::uint64_t size = bytes.size();
  MPI_Request request;
  MPI_Isend(&size, 1, MPI_UINT64_T, to, tag, MPI_COMM_WORLD, &request);
  wait(request, nullptr);
  for (std::size_t at = 0; at < bytes.size(); at += kPiece) {
    const int n = static_cast<int>(std::min(kPiece, bytes.size() - at));
    MPI_Isend(bytes.data() + at, n, MPI_CHAR, to, tag, MPI_COMM_WORLD, &request);
    wait(request, nullptr);
  }
}

Bytes receive(int& from, Tag tag) {
  std::uint64_t size = 0;
  MPI_Request request;
  MPI_Status status;
  MPI_Irecv(&size, 1, MPI_UINT64_T, from < 0 ? MPI_ANY_SOURCE : from, tag, MPI_COMM_WORLD, &request);
  wait(request, &status);
  from = status.MPI_SOURCE;  // the pieces then come from the same sender, in order
  Bytes bytes(size);
  for (std::size_t at = 0; at < bytes.size(); at += kPiece) {
    const int n = static_cast<int>(std::min<std::size_t>(kPiece, bytes.size() - at));
    MPI_Irecv(bytes.data() + at, n, MPI_CHAR, from, tag, MPI_COMM_WORLD, &request);
    wait(request, nullptr);
  }
  return bytes;
}

void broadcast(Bytes& bytes) {
  std::uint64_t size = bytes.size();
  MPI_Request request;
  MPI_Ibcast(&size, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD, &request);
  wait(request, nullptr);
  bytes.resize(size);
  for (std::size_t at = 0; at < bytes.size(); at += kPiece) {
    const int n = static_cast<int>(std::min<std::size_t>(kPiece, bytes.size() - at));
    MPI_Ibcast(bytes.data() + at, n, MPI_CHAR, 0, MPI_COMM_WORLD, &request);
    wait(request, nullptr);
  }
}

std::vector<Bytes> gather(const Bytes& mine) {
  if (rank() != 0) {
    send(0, kTagGather, mine);
    return {};
  }
  std::vector<Bytes> all(static_cast<std::size_t>(n_ranks()));
  all[0] = mine;
  for (int r = 1; r < n_ranks(); ++r) {
    int from = r;
    all[static_cast<std::size_t>(r)] = receive(from, kTagGather);
  }
  return all;
}

void abort_all(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();
}

}  // namespace sdmesh::distributed
