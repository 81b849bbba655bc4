#pragma once
/// The few MPI operations sdmesh-mpi needs, over MPI_COMM_WORLD, on plain byte
/// buffers (distributed/bytes.h). The one file that includes mpi.h is comm.cpp.
/// Waits poll with short sleeps instead of MPI's busy wait, so that an idle rank
/// leaves its cores to the meshing threads (ranks may share a node's cores).
/// Call from the thread that called init() only (MPI_THREAD_FUNNELED).
#include <string>
#include <vector>

#include "distributed/bytes.h"

namespace sdmesh::distributed {

/// MPI_Init_thread (FUNNELED) and MPI_Finalize, for main()'s lifetime.
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

int rank();     ///< this process's rank
int n_ranks();  ///< the number of ranks
/// The name of this rank's host (MPI_Get_processor_name).
std::string host_name();

/// Message tags.
enum Tag : int { kTagRequest = 1, kTagReply = 2, kTagPatches = 3, kTagGather = 4 };

/// Sends bytes to rank `to` (its size first, then the bytes in pieces below 2^31).
void send(int to, Tag tag, const Bytes& bytes);
/// Receives what send() sent from rank `from` (any rank when from < 0); sets
/// from to the sender.
Bytes receive(int& from, Tag tag);
/// Rank 0's bytes to every rank (rank 0 passes them, the others get them).
void broadcast(Bytes& bytes);
/// Every rank's bytes on rank 0, in rank order (rank 0's own first); elsewhere empty.
std::vector<Bytes> gather(const Bytes& mine);
/// Ends every rank at once (MPI_Abort) with code: for a failure that leaves the
/// ranks out of step.
[[noreturn]] void abort_all(int code);

}  // namespace sdmesh::distributed
