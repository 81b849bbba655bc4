// write_front_obj (sdmesh/io.h): what is left of a front that could not close, as
// OBJ line segments over every input point (`sdmesh mesh --debug-front`).
#include <charconv>
#include <string>

#include <sdmesh/io.h>

namespace sdmesh {

void write_front_obj(const std::string& path, const Model& model,
                     const std::vector<std::array<std::uint32_t, 2>>& front) {
  std::string text = "# front left when meshing stopped: " + std::to_string(front.size()) +
                     " directed segments (the unmeshed side is on their left)\n";
  char buf[128];
  for (const Point3& p : model.points) {
    char* end = buf;
    for (double c : {p.x, p.y, p.z}) {
      *end++ = ' ';
      end = std::to_chars(end, buf + sizeof buf, c).ptr;
    }
    text += "v";
    text.append(buf, end);
    text += "\n";
  }
  for (const auto& s : front) text += "l " + std::to_string(s[0] + 1) + " " + std::to_string(s[1] + 1) + "\n";
  write_file_atomic(path, text);
}

}  // namespace sdmesh
