#include "survplan/formats/path_csv.hpp"

#include <iterator>

#include <fmt/format.h>

#include "survplan/system/files.hpp"

namespace survplan {

std::string path_csv(const Path& path, int per_segment) {
  std::string out = "segment,u,x,y,z\n";
  for (std::size_t k = 0; k < path.segments.size(); ++k)
    for (int i = 0; i <= per_segment; ++i) {
      const double u = static_cast<double>(i) / per_segment;
      const Vec3 p = position(path.segments[k], u);
      fmt::format_to(std::back_inserter(out), "{},{:.4g},{:.7g},{:.7g},{:.7g}\n", k, u, p.x(), p.y(), p.z());
    }
  return out;
}

void write_path_csv(const Path& path, int per_segment, const std::string& file) {
  write_file_atomically(file, path_csv(path, per_segment));
}

}  // namespace survplan
