#include "steadymap/pipeline/checkpoint.h"

#include <cerrno>
#include <fstream>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"

// Non-intrusive serialisation of the plain structs involved.
namespace boost::serialization {

template <class A>
void serialize(A& a, steadymap::CellKey& k, unsigned) {
  a& k.x& k.y& k.z;
}
template <class A>
void serialize(A& a, steadymap::NdtCell& c, unsigned) {
  a& c.n& c.log_odds;
  for (float& v : c.mean) a& v;
  for (float& v : c.scatter) a& v;
  for (std::uint32_t& v : c.class_points) a& v;
}
template <class A>
void serialize(A& a, steadymap::Submap& s, unsigned) {
  a& s.key& s.keys& s.cells;
}
template <class A>
void serialize(A& a, steadymap::BuilderCounters& c, unsigned) {
  a& c.scans& c.points& c.points_fused& c.points_out_of_range& c.rays& c.voxels_traversed& c.free_cell_updates;
}
template <class A>
void serialize(A& a, Eigen::Vector3d& v, unsigned) {
  a& v.x()& v.y()& v.z();
}
template <class A>
void serialize(A& a, Eigen::Vector2d& v, unsigned) {
  a& v.x()& v.y();
}
template <class A>
void serialize(A& a, Eigen::Vector2f& v, unsigned) {
  a& v.x()& v.y();
}
template <class A>
void serialize(A& a, steadymap::Track& t, unsigned) {
  a& t.id& t.stamps_us& t.positions& t.registered& t.last_points& t.velocity& t.motion& t.speed& t.extent& t.velocity_valid;
  a& t.movable& t.labelled& t.moving& t.observations& t.point_counts& t.motion_labels;
}
template <class A>
void serialize(A& a, steadymap::CheckpointState& s, unsigned) {
  a& s.fingerprint& s.next_scan& s.counters& s.submaps& s.tracks& s.next_track_id& s.tracker_last_stamp& s.tracker_traversal;
  a& s.tracker_motion_labels_seen;
  a& s.streamed;
  a& s.scans_used& s.scans_without_pose;
}

}  // namespace boost::serialization

namespace steadymap {
namespace {

constexpr const char* kMagic = "steadymap-checkpoint";
constexpr int kVersion = 2;  // 2: tracks' label counts

template <class T>
void save_file(const std::string& path, const T& value) {
  write_atomically(path, [&](const std::string& tmp) {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw InputError(located(path, "", "cannot write checkpoint file " + tmp + " (" +
                                             system_reason("is another build using this checkpoint folder?") + ")"));
    }
    {
      boost::archive::binary_oarchive ar(out);
      const std::string magic = kMagic;
      int version = kVersion;
      ar << magic << version << value;
    }
    out.flush();
    if (!out) throw InputError(located(path, "", "cannot write checkpoint file (" + system_reason("disk full?") + ")"));
  });
}

template <class T>
T load_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(located(path, "", "cannot open checkpoint file"));
  T value;
  try {
    boost::archive::binary_iarchive ar(in);
    std::string magic;
    int version = 0;
    ar >> magic;
    if (magic != kMagic) throw InputError(located(path, "header", "expected a steadymap checkpoint"));
    ar >> version;
    if (version != kVersion) {
      throw InputError(located(path, "header", "expected checkpoint version " + std::to_string(kVersion) + ", found " +
                                                   std::to_string(version)));
    }
    ar >> value;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // archive_exception, bad_alloc or length_error on a corrupt size
    throw InputError(located(path, "", std::string("truncated or corrupt checkpoint file (") + e.what() + ")"));
  }
  return value;
}

}  // namespace

void save_checkpoint_state(const std::string& path, const CheckpointState& state) { save_file(path, state); }
CheckpointState load_checkpoint_state(const std::string& path) { return load_file<CheckpointState>(path); }
void save_submap_file(const std::string& path, const Submap& submap) { save_file(path, submap); }
Submap load_submap_file(const std::string& path) { return load_file<Submap>(path); }

}  // namespace steadymap
