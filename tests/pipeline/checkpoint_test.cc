// Checkpoint files: exact round trip, and clear errors for truncated or foreign files.
#include <gtest/gtest.h>

#include "steadymap/formats/core/error.h"
#include "steadymap/pipeline/checkpoint.h"
#include "test_util.h"

namespace steadymap {
namespace {

CheckpointState sample_state() {
  CheckpointState s;
  s.fingerprint = "classes=S\ntraversal=/data/x\n";
  s.next_scan = 1234;
  s.counters.scans = 1234;
  s.counters.voxels_traversed = 987654321;
  Submap sub;
  sub.key = {1, -2, 0};
  for (int i = 0; i < 50; ++i) {
    sub.keys.push_back({333 + i, -400, -3});
    NdtCell c;
    c.n = static_cast<std::uint32_t>(i);
    c.log_odds = -0.2f * i + 0.123f;
    c.mean = {0.1f * i, -0.05f, 0.25f};
    c.scatter = {1.0f, 0.1f, 0.0f, 2.0f, 0.3f, 0.5f};
    c.class_points = {static_cast<std::uint32_t>(i), 1u, 0u};
    sub.cells.push_back(c);
  }
  s.submaps = {sub};
  Track t;
  t.id = 77;
  t.stamps_us = {1000, 51000};
  t.positions = {{1, 2, 3}, {1.5, 2, 3}};
  t.registered = {{1, 2}, {1.4, 2}};
  t.last_points = {{1.0f, 2.0f}, {1.1f, 2.05f}};
  t.velocity = {10, 0, 0};
  t.motion = {8, 0};
  t.speed = 8;
  t.extent = 4.4;
  t.velocity_valid = t.moving = true;
  t.observations = 2;
  t.point_counts = {120, 131};
  t.motion_labels = {0, 4};
  s.tracks = {t};
  s.tracker_motion_labels_seen = true;
  s.next_track_id = 78;
  s.tracker_last_stamp = 51000;
  s.tracker_traversal = 1;
  s.streamed = {{0, 0, 0}, {5, 5, -1}};
  s.scans_used = 1200;
  return s;
}

TEST(Checkpoint, StateRoundTripIsExact) {
  const auto dir = test::scratch_dir("checkpoint_round_trip");
  const CheckpointState s = sample_state();
  save_checkpoint_state((dir / "state.bin").string(), s);
  const CheckpointState r = load_checkpoint_state((dir / "state.bin").string());
  EXPECT_EQ(r.fingerprint, s.fingerprint);
  EXPECT_EQ(r.next_scan, 1234u);
  EXPECT_EQ(r.counters.voxels_traversed, 987654321u);
  ASSERT_EQ(r.submaps.size(), 1u);
  EXPECT_EQ(r.submaps[0].key, s.submaps[0].key);
  EXPECT_EQ(r.submaps[0].keys, s.submaps[0].keys);
  for (std::size_t i = 0; i < s.submaps[0].cells.size(); ++i) EXPECT_EQ(r.submaps[0].cells[i], s.submaps[0].cells[i]);
  ASSERT_EQ(r.tracks.size(), 1u);
  EXPECT_EQ(r.tracks[0].id, 77u);
  EXPECT_EQ(r.tracks[0].positions[1], s.tracks[0].positions[1]);
  EXPECT_EQ(r.tracks[0].last_points[1], s.tracks[0].last_points[1]);
  EXPECT_EQ(r.tracks[0].extent, 4.4);
  EXPECT_TRUE(r.tracks[0].moving);
  EXPECT_EQ(r.tracks[0].point_counts, (std::vector<std::uint32_t>{120, 131}));
  EXPECT_EQ(r.tracks[0].motion_labels, (std::vector<std::uint32_t>{0, 4}));
  EXPECT_TRUE(r.tracker_motion_labels_seen);
  EXPECT_EQ(r.next_track_id, 78u);
  EXPECT_EQ(r.tracker_traversal, 1u);
  EXPECT_EQ(r.streamed, s.streamed);
  EXPECT_TRUE(test::no_temporary_files(dir));
}

TEST(Checkpoint, TruncatedOrForeignFilesAreRefused) {
  const auto dir = test::scratch_dir("checkpoint_bad");
  const std::string path = (dir / "state.bin").string();
  save_checkpoint_state(path, sample_state());
  std::vector<char> bytes = test::read_bytes(path);
  test::write_bytes(path, std::vector<char>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(bytes.size() / 2)));
  EXPECT_THROW(load_checkpoint_state(path), InputError);
  test::write_text(path, "not a checkpoint at all");
  try {
    load_checkpoint_state(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_checkpoint_state((dir / "missing.bin").string()), InputError);
  // A submap file is not a state file.
  save_submap_file(path, sample_state().submaps[0]);
  EXPECT_THROW(load_checkpoint_state(path), InputError);
  EXPECT_EQ(load_submap_file(path).keys.size(), 50u);
}

}  // namespace
}  // namespace steadymap
