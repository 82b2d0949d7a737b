#pragma once
// Test helper: the bytes of an archive with one byte flipped in the middle of a dataset's first
// chunk (so that the chunk's Fletcher-32 checksum fails). Needs the HDF5 headers.
#include <hdf5.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "test_util.h"

namespace steadymap::testing {

inline std::vector<char> flip_in_first_chunk(const std::string& path, const std::string& dataset, char mask) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t ds = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  haddr_t offset = 0;
  hsize_t size = 0;
  const hsize_t origin[2] = {0, 0};
  EXPECT_GE(H5Dget_chunk_info_by_coord(ds, origin, nullptr, &offset, &size), 0) << dataset;
  H5Dclose(ds);
  H5Fclose(f);
  EXPECT_GT(size, 8u);
  auto bytes = test::read_bytes(path);
  bytes[offset + size / 2] ^= mask;
  return bytes;
}

}  // namespace steadymap::testing
