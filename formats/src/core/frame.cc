#include "steadymap/formats/core/frame.h"

#include "steadymap/formats/core/error.h"

namespace steadymap {

MapFrame parse_map_frame(const std::string& name, const std::string& what) {
  if (name == "frd") return MapFrame::kFrd;
  if (name == "flu") return MapFrame::kFlu;
  throw InputError(what + ": expected frd (x forward, y right, z down: the archive's) or flu (x forward, y left, z up: REP-103), found '" +
                   name + "'");
}

const char* to_string(MapFrame frame) { return frame == MapFrame::kFlu ? "flu" : "frd"; }

}  // namespace steadymap
