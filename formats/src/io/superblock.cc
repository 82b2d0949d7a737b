// The HDF5 superblock, read and validated without libhdf5 (HDF5 File Format Specification, §II.A
// "Disk Format: Level 0A - Format Signature and Superblock"; versions 0-3, 8-byte offsets/lengths).
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "steadymap/formats/io/archive_check.h"

namespace steadymap {
namespace {

constexpr unsigned char kSignature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
constexpr std::uint64_t kUndefined = ~std::uint64_t{0};
constexpr std::size_t kV0Size = 96, kV1Size = 100, kV2Size = 48;

std::uint64_t u64le(const unsigned char* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}
std::uint32_t u32le(const unsigned char* p) { return p[0] | p[1] << 8 | p[2] << 16 | std::uint32_t{p[3]} << 24; }
std::uint32_t rot(std::uint32_t x, int k) { return (x << k) | (x >> (32 - k)); }

std::string num(std::uint64_t v) { return std::to_string(v); }

/// The addresses every superblock version has, checked against each other and the file size.
std::string check_addresses(SuperblockCheck* c, std::uint64_t base, std::uint64_t eof, std::uint64_t root) {
  if (base != 0 && base != c->offset) return "base address " + num(base) + ", expected 0 or the superblock's offset " + num(c->offset);
  c->eof_address = base + eof;
  if (eof == kUndefined || c->eof_address > c->file_size) {
    return "end-of-file address " + num(eof) + " beyond the file's " + num(c->file_size) + " bytes (truncated?)";
  }
  if (root == kUndefined || root >= eof) return "root object address " + num(root) + " outside the file's " + num(eof) + " bytes";
  return "";
}

std::string check_v0_v1(SuperblockCheck* c, const unsigned char* s, std::size_t have) {
  const std::size_t size = c->version == 0 ? kV0Size : kV1Size;
  if (have < size) return "superblock version " + num(c->version) + " needs " + num(size) + " bytes, the file ends first";
  if (s[9] != 0 || s[10] != 0 || s[12] != 0) return "free-space, root symbol table and shared header versions must be 0";
  if (s[13] != 8 || s[14] != 8) return "expected 8-byte offsets and lengths, found " + num(s[13]) + " and " + num(s[14]);
  if ((s[16] | s[17] << 8) == 0 || (s[18] | s[19] << 8) == 0) return "group B-tree K values must be positive";
  const unsigned char* a = s + (c->version == 0 ? 24 : 28);
  const std::uint64_t base = u64le(a), free_space = u64le(a + 8), eof = u64le(a + 16), driver = u64le(a + 24);
  const std::uint64_t root = u64le(a + 32 + 8);  // root symbol table entry: link name offset, object header address
  if (driver != kUndefined) return "a driver information block (address " + num(driver) + "): not a single-file archive";
  std::string why = check_addresses(c, base, eof, root);
  if (why.empty() && free_space != kUndefined && free_space >= eof) why = "free-space address " + num(free_space) + " outside the file";
  return why;
}

std::string check_v2_v3(SuperblockCheck* c, const unsigned char* s, std::size_t have) {
  if (have < kV2Size) return "superblock version " + num(c->version) + " needs 48 bytes, the file ends first";
  const std::uint32_t stored = u32le(s + 44), computed = lookup3_checksum(s, 44);
  if (stored != computed) return "superblock checksum " + num(stored) + ", computed " + num(computed) + " (corrupt superblock)";
  if (s[9] != 8 || s[10] != 8) return "expected 8-byte offsets and lengths, found " + num(s[9]) + " and " + num(s[10]);
  const std::uint64_t base = u64le(s + 12), extension = u64le(s + 20), eof = u64le(s + 28), root = u64le(s + 36);
  std::string why = check_addresses(c, base, eof, root);
  if (why.empty() && extension != kUndefined && extension >= eof) why = "superblock extension address " + num(extension) + " outside the file";
  return why;
}

}  // namespace

std::uint32_t lookup3_checksum(const void* data, std::size_t size, std::uint32_t initval) {
  const auto* k = static_cast<const unsigned char*>(data);
  std::uint32_t a, b, c;
  a = b = c = 0xdeadbeef + static_cast<std::uint32_t>(size) + initval;
  for (; size > 12; size -= 12, k += 12) {
    a += u32le(k), b += u32le(k + 4), c += u32le(k + 8);
    a -= c, a ^= rot(c, 4), c += b;
    b -= a, b ^= rot(a, 6), a += c;
    c -= b, c ^= rot(b, 8), b += a;
    a -= c, a ^= rot(c, 16), c += b;
    b -= a, b ^= rot(a, 19), a += c;
    c -= b, c ^= rot(b, 4), b += a;
  }
  if (size == 0) return c;
  unsigned char tail[12] = {0};
  std::memcpy(tail, k, size);
  a += u32le(tail), b += u32le(tail + 4), c += u32le(tail + 8);
  c ^= b, c -= rot(b, 14);
  a ^= c, a -= rot(c, 11);
  b ^= a, b -= rot(a, 25);
  c ^= b, c -= rot(b, 16);
  a ^= c, a -= rot(c, 4);
  b ^= a, b -= rot(a, 14);
  c ^= b, c -= rot(b, 24);
  return c;
}

SuperblockCheck check_superblock(const std::string& path) {
  SuperblockCheck c;
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    c.problem = "cannot open map archive (no such file or not readable)";
    return c;
  }
  c.readable = std::fseek(f, 0, SEEK_END) == 0;
  const long end = c.readable ? std::ftell(f) : -1;
  c.file_size = end > 0 ? static_cast<std::uint64_t>(end) : 0;
  // HDF5 looks for the signature at 0 and at every power of two from 512 (a user block before it).
  unsigned char s[kV1Size] = {0};
  std::size_t have = 0;
  for (std::uint64_t at = 0; at + sizeof kSignature <= c.file_size && !c.signature_found; at = at ? 2 * at : 512) {
    have = std::fseek(f, static_cast<long>(at), SEEK_SET) == 0 ? std::fread(s, 1, sizeof s, f) : 0;
    c.signature_found = have >= sizeof kSignature && std::memcmp(s, kSignature, sizeof kSignature) == 0;
    c.offset = at;
  }
  std::fclose(f);
  if (!c.signature_found) {
    c.problem = c.file_size == 0 ? "expected an HDF5 map archive, found an empty file"
                                 : "expected an HDF5 map archive, found no HDF5 signature (not HDF5, or truncated)";
    return c;
  }
  if (have <= 8) {
    c.problem = "file too short to be HDF5: " + num(c.file_size) + " bytes, the superblock after the signature at byte " +
                num(c.offset) + " is missing";
    return c;
  }
  c.version = s[8];
  if (c.version == 0 || c.version == 1) {
    c.problem = check_v0_v1(&c, s, have);
  } else if (c.version == 2 || c.version == 3) {
    c.problem = check_v2_v3(&c, s, have);
  } else {
    c.problem = "superblock version " + num(static_cast<std::uint64_t>(c.version)) + ", expected 0 to 3";
  }
  if (!c.problem.empty()) c.problem = "HDF5 superblock at byte " + num(c.offset) + ": " + c.problem;
  return c;
}

}  // namespace steadymap
