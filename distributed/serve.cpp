// The other ranks' loop (distributed/commands.h): one broadcast command at a time.
#include "distributed/comm.h"
#include "distributed/commands.h"

namespace sdmesh::distributed {

void serve() {
  for (;;) {
    Bytes bytes;
    broadcast(bytes);
    ByteReader in(bytes);
    switch (in.get<Command>()) {
      case Command::kStop: return;
      case Command::kMesh: serve_mesh(in); break;
      case Command::kBatch: serve_batch(in); break;
      case Command::kMeshPartitioned: serve_mesh_partitioned(in); break;
    }
  }
}

void stop_serving() {
  ByteWriter command;
  command.put(Command::kStop);
  broadcast(command.bytes());
}

}  // namespace sdmesh::distributed
