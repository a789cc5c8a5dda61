// Corrupt checkpoints: every size and count a file declares is checked against the bytes present
// before anything is sized by it, and both readers (load, loadLabelledVoxels) refuse the same
// files. The work a corrupt file costs is bounded by counting the bytes the reader allocates.

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <new>

#include "ooe/mapping/semantic_map.h"
#include "ooe/mapping/tests/test_scenes.h"

// While armed, every allocation is counted and one above kRefuseBytes is refused, so a reader
// that sizes a buffer from a corrupt field fails the test with bad_alloc instead of taking the
// machine's memory.
namespace alloc_probe {
std::atomic<bool> armed{false};
std::atomic<uint64_t> total{0}, largest{0}, refused{0};
constexpr size_t kRefuseBytes = size_t{64} << 20;
}  // namespace alloc_probe

// GCC takes the malloc/free inside replacements for a new/free mismatch.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(size_t n) {
  if (alloc_probe::armed.load(std::memory_order_relaxed)) {
    alloc_probe::total += n;
    uint64_t seen = alloc_probe::largest.load();
    while (n > seen && !alloc_probe::largest.compare_exchange_weak(seen, n)) {
    }
    if (n > alloc_probe::kRefuseBytes) {
      ++alloc_probe::refused;
      throw std::bad_alloc();
    }
  }
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace ooe::mapping::checkpoint_corrupt_test {
namespace {

using Bytes = std::vector<uint8_t>;

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("ooe_map_corrupt_test_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

Bytes readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void writeAll(const std::string& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

template <class T>
T getAt(const Bytes& b, size_t at) {
  T v;
  std::memcpy(&v, b.data() + at, sizeof(T));
  return v;
}
template <class T>
void setAt(Bytes* b, size_t at, T v) {
  std::memcpy(b->data() + at, &v, sizeof(T));
}

// Header offsets (mapping/checkpoint.cc): magic 0, version 8, voxel size 12, voxels per side 20,
// uncompressed size 24, compressed size 32, CRC 40; the zlib stream from 44.
constexpr size_t kVoxelsPerSideAt = 20, kRawAt = 24, kCompAt = 32, kCrcAt = 40, kHeader = 44;
constexpr size_t kLabelBytes = 53;  // Version 4 (mapping/checkpoint.cc).

// A checkpoint split into header and payload, with where the payload's counts are.
struct MapFile {
  Bytes header, payload;
  size_t block_count_at = 0, first_block_at = 0, label_count_at = 0, first_label_at = 0;
  size_t first_block_bytes = 0;
};

MapFile split(const Bytes& file) {
  MapFile f;
  f.header.assign(file.begin(), file.begin() + kHeader);
  uLongf raw_size = getAt<uint64_t>(file, kRawAt);
  f.payload.resize(raw_size);
  EXPECT_EQ(uncompress(f.payload.data(), &raw_size, file.data() + kHeader, file.size() - kHeader),
            Z_OK);
  const Bytes& p = f.payload;
  size_t at = 4;
  for (uint32_t i = 0, n = getAt<uint32_t>(p, 0); i < n; ++i) {
    at += 4 + getAt<uint32_t>(p, at);  // Name.
    const uint8_t type = p[at++];
    at += type == 0 ? 8 : type == 1 ? 4 : type == 2 ? 1 : 4 + getAt<uint32_t>(p, at);
  }
  f.block_count_at = at;
  f.first_block_at = at + 4;
  const uint32_t n = getAt<uint32_t>(file, kVoxelsPerSideAt);
  const size_t mask_bytes = (static_cast<size_t>(n) * n * n + 7) / 8;
  at = f.first_block_at;
  for (uint32_t b = 0, blocks = getAt<uint32_t>(p, f.block_count_at); b < blocks; ++b) {
    const size_t bytes = 16 + mask_bytes + 8 * static_cast<size_t>(getAt<uint32_t>(p, at + 12));
    if (b == 0) f.first_block_bytes = bytes;
    at += bytes;
  }
  f.label_count_at = at;
  f.first_label_at = at + 4;
  EXPECT_EQ(f.first_label_at + kLabelBytes * getAt<uint32_t>(p, at), p.size());
  return f;
}

// Compresses the payload and writes a header that matches it (sizes, CRC): only the payload's own
// content is wrong.
Bytes join(const MapFile& f) {
  Bytes comp(compressBound(f.payload.size()));
  uLongf comp_size = comp.size();
  EXPECT_EQ(compress2(comp.data(), &comp_size, f.payload.data(), f.payload.size(), 1), Z_OK);
  Bytes out = f.header;
  setAt<uint64_t>(&out, kRawAt, f.payload.size());
  setAt<uint64_t>(&out, kCompAt, comp_size);
  setAt<uint32_t>(&out, kCrcAt,
                  static_cast<uint32_t>(crc32(0L, f.payload.data(), f.payload.size())));
  out.insert(out.end(), comp.begin(), comp.begin() + static_cast<std::ptrdiff_t>(comp_size));
  return out;
}

// A small labelled map: floor and box seen from three poses, the box detected.
SemanticMap makeMap() {
  MapConfig config;
  config.voxels_per_side = 8;
  SemanticMap map(config);
  test::Scene scene;
  scene.planes.push_back({Eigen::Vector3d::UnitZ(), 0.03});
  scene.boxes.push_back({Eigen::Vector3d(2.05, -0.43, 0.03), Eigen::Vector3d(2.65, 0.37, 1.03)});
  const Eigen::Vector3d cam(0.02, -0.03, 0.55), target(2.05, -0.03, 0.55);
  for (int k = -1; k <= 1; ++k) {
    const Eigen::Vector3d p = cam + Eigen::Vector3d(0, 0.1 * k, 0);
    map.integrate(test::render(scene, test::paperCamera(), test::lookAt(p, target)));
  }
  Detection d;
  d.x = 140, d.y = 60, d.w = 40, d.h = 60, d.confidence = 0.8;
  map.label({d}, test::paperCamera(), test::lookAt(cam, target), cam);
  return map;
}

struct Outcome {
  bool input_error = false;
  std::string what;
  uint64_t allocated = 0, largest = 0, refused = 0;
};

Outcome measure(const std::function<void()>& read) {
  Outcome o;
  alloc_probe::total = 0;
  alloc_probe::largest = 0;
  alloc_probe::refused = 0;
  alloc_probe::armed = true;
  try {
    read();
    o.what = "read without an error";
  } catch (const InputError& e) {
    o.input_error = true;
    o.what = e.what();
  } catch (const std::exception& e) {
    o.what = std::string("not an InputError: ") + e.what();
  }
  alloc_probe::armed = false;
  o.allocated = alloc_probe::total;
  o.largest = alloc_probe::largest;
  o.refused = alloc_probe::refused;
  return o;
}

class CorruptCheckpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(makeMap().save(good_path_).ok());
    good_ = readAll(good_path_);
    ASSERT_GT(good_.size(), kHeader);
    valid_ = split(good_);
    ASSERT_GT(getAt<uint32_t>(valid_.payload, valid_.block_count_at), 1u);
    ASSERT_GT(getAt<uint32_t>(valid_.payload, valid_.label_count_at), 1u);
    // A valid file's reads, for scale: each allocates at least its payload (the probe works).
    const Outcome full = measure([&] { SemanticMap::load(good_path_); });
    const Outcome labels = measure([&] { SemanticMap::loadLabelledVoxels(good_path_); });
    ASSERT_EQ(full.what, "read without an error");
    ASSERT_EQ(labels.what, "read without an error");
    EXPECT_GE(full.allocated, valid_.payload.size());
    EXPECT_GE(labels.allocated, valid_.payload.size());
    // A corrupt file may cost what reading this valid one costs, a few times its payload: far
    // below what any of the corrupted fields declares.
    budget_ = 4 * valid_.payload.size() + (size_t{1} << 20);
  }
  void TearDown() override {
    std::remove(good_path_.c_str());
    std::remove(bad_path_.c_str());
  }

  // Both readers refuse `bytes` with an InputError naming the file and `needle`, allocating
  // within the budget.
  void expectRefused(const Bytes& bytes, const std::string& needle, const std::string& label) {
    writeAll(bad_path_, bytes);
    for (bool labels_only : {false, true}) {
      const Outcome o = measure([&] {
        if (labels_only)
          SemanticMap::loadLabelledVoxels(bad_path_);
        else
          SemanticMap::load(bad_path_);
      });
      const std::string reader = labels_only ? "loadLabelledVoxels" : "load";
      SCOPED_TRACE(label + ", " + reader + ": " + o.what);
      EXPECT_TRUE(o.input_error);
      EXPECT_NE(o.what.find(bad_path_), std::string::npos);
      EXPECT_NE(o.what.find(needle), std::string::npos);
      EXPECT_EQ(o.refused, 0u) << "largest request " << o.largest;
      EXPECT_LE(o.allocated, budget_);
    }
  }

  Bytes withHeader(size_t at, uint64_t v) const {
    Bytes b = good_;
    setAt<uint64_t>(&b, at, v);
    return b;
  }
  Bytes withPayloadU32(size_t at, uint32_t v) const {
    MapFile f = valid_;
    setAt<uint32_t>(&f.payload, at, v);
    return join(f);
  }

  std::string good_path_ = tempPath("good.map"), bad_path_ = tempPath("bad.map");
  Bytes good_;
  MapFile valid_;
  uint64_t budget_ = 0;
};

TEST_F(CorruptCheckpoint, DeclaredUncompressedSizeIsCheckedBeforeItIsAllocated) {
  const uint64_t comp = getAt<uint64_t>(good_, kCompAt), raw = getAt<uint64_t>(good_, kRawAt);
  // Far beyond what the compressed bytes can hold (zlib expands at most 1032:1).
  expectRefused(withHeader(kRawAt, 1032 * comp + 1), "zlib's 1032:1", "1032 x compressed + 1");
  expectRefused(withHeader(kRawAt, (uint64_t{1} << 34) - 1), "exceeds the limit", "16 GiB");
  expectRefused(withHeader(kRawAt, std::numeric_limits<uint64_t>::max()), "exceeds the limit",
                "2^64 - 1");
  expectRefused(withHeader(kRawAt, 0), "below the smallest payload", "0");
  // Within the ratio, so only inflating tells: the buffer follows the stream, not the header.
  expectRefused(withHeader(kRawAt, 1000 * comp), "decodes to " + std::to_string(raw) + " bytes",
                "1000 x compressed");
  expectRefused(withHeader(kRawAt, raw + 1), "decodes to " + std::to_string(raw) + " bytes",
                "one more");
  expectRefused(withHeader(kRawAt, raw - 1), "decodes to more than the declared", "one fewer");
}

TEST_F(CorruptCheckpoint, CompressedSizeMustMatchTheFile) {
  const uint64_t comp = getAt<uint64_t>(good_, kCompAt);
  expectRefused(withHeader(kCompAt, std::numeric_limits<uint64_t>::max()), "truncated", "2^64 - 1");
  expectRefused(withHeader(kCompAt, comp + 1), "truncated", "one more");
  expectRefused(withHeader(kCompAt, comp - 1), "trailing bytes", "one fewer");
}

TEST_F(CorruptCheckpoint, CountsInsideThePayloadAreCheckedAgainstItsBytes) {
  // The re-encoded valid payload still reads (the edits below are the only corruption).
  writeAll(bad_path_, join(valid_));
  EXPECT_EQ(SemanticMap::loadLabelledVoxels(bad_path_).size(),
            getAt<uint32_t>(valid_.payload, valid_.label_count_at));
  const uint32_t blocks = getAt<uint32_t>(valid_.payload, valid_.block_count_at);
  const uint32_t labels = getAt<uint32_t>(valid_.payload, valid_.label_count_at);
  for (uint32_t n : {0xFFFFFFFFu, 0x80000000u, 1000000u})
    expectRefused(withPayloadU32(valid_.block_count_at, n), "block count " + std::to_string(n),
                  "block count " + std::to_string(n));
  // A block more or fewer than stored: the labels no longer fill the payload.
  expectRefused(withPayloadU32(valid_.block_count_at, blocks - 1), "corrupt map file",
                "one block fewer");
  expectRefused(withPayloadU32(valid_.block_count_at, blocks + 1), "corrupt map file",
                "one block more");
  // A block's observed voxel count.
  const size_t count_at = valid_.first_block_at + 12;
  const uint32_t observed = getAt<uint32_t>(valid_.payload, count_at);
  expectRefused(withPayloadU32(count_at, 0xFFFFFFFFu), "observed voxel count", "observed 2^32-1");
  ASSERT_GT(observed, 0u);  // Only blocks with observed voxels are stored.
  expectRefused(withPayloadU32(count_at, observed - 1), "mask and count disagree", "observed - 1");
  for (uint32_t n : {0xFFFFFFFFu, 0x10000000u, labels + 1, labels - 1})
    expectRefused(withPayloadU32(valid_.label_count_at, n), "label count " + std::to_string(n),
                  "label count " + std::to_string(n));
  // Config: the field count, and the first field name's length.
  expectRefused(withPayloadU32(0, 0xFFFFFFFFu), "config field count", "2^32-1 fields");
  expectRefused(withPayloadU32(4, 0xFFFFFFF0u), "payload ends inside config", "name length");
}

// A repeat is corruption for both readers (the full load used to keep the last copy of a
// labelled voxel and the labels-only read to list both).
TEST_F(CorruptCheckpoint, RepeatedLabelledVoxelOrBlockIsRefusedByBothReaders) {
  MapFile f = valid_;
  const auto label = f.payload.begin() + static_cast<std::ptrdiff_t>(f.first_label_at);
  const Bytes first_label(label, label + kLabelBytes);
  Bytes changed = first_label;
  changed[14] ^= 1;  // The repeat disagrees on the frontier flag: still the same voxel.
  f.payload.insert(label + kLabelBytes, changed.begin(), changed.end());
  setAt<uint32_t>(&f.payload, f.label_count_at, getAt<uint32_t>(f.payload, f.label_count_at) + 1);
  const std::string where = "(" + std::to_string(getAt<int32_t>(first_label, 0)) + ", " +
                            std::to_string(getAt<int32_t>(first_label, 4)) + ", " +
                            std::to_string(getAt<int32_t>(first_label, 8)) + ")";
  expectRefused(join(f), "labelled voxel " + where + " repeats", "repeated label");

  f = valid_;
  const auto block = f.payload.begin() + static_cast<std::ptrdiff_t>(f.first_block_at);
  const Bytes first_block(block, block + static_cast<std::ptrdiff_t>(f.first_block_bytes));
  f.payload.insert(block + static_cast<std::ptrdiff_t>(f.first_block_bytes), first_block.begin(),
                   first_block.end());
  setAt<uint32_t>(&f.payload, f.block_count_at, getAt<uint32_t>(f.payload, f.block_count_at) + 1);
  expectRefused(join(f), "repeats", "repeated block");
}

// The labels-only read checks the TSDF values it skips, as the full load does.
TEST_F(CorruptCheckpoint, BothReadersRefuseANonFiniteTsdfValue) {
  MapFile f = valid_;
  const uint32_t n = getAt<uint32_t>(good_, kVoxelsPerSideAt);
  const size_t observed = getAt<uint32_t>(f.payload, f.first_block_at + 12);
  // The first distance's bytes are planar: byte k at dist_at + k * observed. 0x7FC00000 is a NaN.
  const size_t dist_at = f.first_block_at + 16 + (static_cast<size_t>(n) * n * n + 7) / 8;
  const uint8_t nan[4] = {0x00, 0x00, 0xC0, 0x7F};
  for (int k = 0; k < 4; ++k) f.payload[dist_at + k * observed] = nan[k];
  expectRefused(join(f), "non-finite TSDF value", "NaN distance");
}

// A label's stored ray start (version 4, the last 12 bytes of a labelled voxel) is checked too.
TEST_F(CorruptCheckpoint, BothReadersRefuseANonFiniteRayOrigin) {
  MapFile f = valid_;
  const size_t origin_y_at = f.first_label_at + kLabelBytes - 8;
  const uint8_t nan[4] = {0x00, 0x00, 0xC0, 0x7F};
  for (int k = 0; k < 4; ++k) f.payload[origin_y_at + k] = nan[k];
  expectRefused(join(f), "non-finite label value", "NaN origin");
}

}  // namespace
}  // namespace ooe::mapping::checkpoint_corrupt_test
