#pragma once
// A path sampled for plotting.
#include <string>

#include "survplan/model/path.hpp"

namespace survplan {

/// CSV `segment,u,x,y,z`: each segment at `per_segment` + 1 evenly spaced values of u (what plots draw), written
/// atomically.
std::string path_csv(const Path& path, int per_segment);
void write_path_csv(const Path& path, int per_segment, const std::string& file);

}  // namespace survplan
