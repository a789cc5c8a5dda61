// Checkpoints: versioned, zlib-compressed binary map files. A trial saves one every
// checkpoint_period_s (30 s, paper §IV-A); the analysis recomputes found times from them offline.
//
// File layout (little-endian):
//   char[8]  magic "OOEMAP\r\n"
//   u32      format version (kVersion = 4; load() reads 1 to 4)
//   f64      voxel size [m]
//   u32      voxels per block side
//   u64      payload size, uncompressed
//   u64      payload size, compressed
//   u32      CRC-32 of the uncompressed payload
//   payload (zlib):
//     u32 config field count, then per field: str name, u8 type (0 double, 1 int, 2 bool,
//       3 str), value
//     u32 TSDF block count, then per block (sorted by index): i32 x, y, z; then
//       version 2: u32 count of observed voxels (weight > 0), n^3 / 8 bytes bitmask of them (bit i
//         of byte i / 8 = voxel i, linear index x + n (y + n z)), then their distances and their
//         weights as f32 in voxel order, each array byte-planar;
//       version 1: all n^3 distances and n^3 weights as f32, each array byte-planar
//     (versions 2 and 3 store the blocks alike)
//     (byte-planar: all first bytes, then all second bytes, ...: zlib finds the redundancy of the
//     float exponents)
//     u32 labelled voxel count, then per voxel (sorted): i32 x, y, z; u16 label; u8 frontier;
//         f32 confidence; f32 direction x, y, z; version 3 adds u16 detections, f32 first and
//         last labelling time [s] (-1: unknown; versions 1-2 load with 0 detections, times -1);
//         version 4 adds f32 x(t_det) x, y, z, the detection ray's start (versions 1-3 load
//         c_m - direction)
// The reader trusts no length (a corrupt or hostile file must fail fast and small): the payload
// sizes are checked against the file's bytes, the declared uncompressed size against zlib's
// 1032:1 ceiling and kMaxPayloadBytes, the stream is inflated into a buffer grown with the bytes
// it really yields, and every count against the payload bytes left before anything is sized by
// it. A repeated block or labelled voxel is corruption for load() and loadLabelledVoxels() alike,
// and both check the same TSDF and label values, so they accept exactly the same files.
// Version 2 stores only observed voxels (a third of an explored maze's block voxels): the explored
// paper maze's save took ~80-100 ms in version 1, most of it building, zeroing and copying a 4 MB
// payload. The ESDF is not stored: it is rebuilt (rebuildEsdf()) at the first ESDF read of a
// loaded map.

#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_set>

#include "ooe/common/numbers.h"
#include "ooe/common/status.h"
#include "ooe/mapping/map_impl.h"

namespace ooe::mapping {

namespace {

constexpr char kMagic[8] = {'O', 'O', 'E', 'M', 'A', 'P', '\r', '\n'};
constexpr uint32_t kVersion = 4;
constexpr size_t kHeaderBytes = 8 + 4 + 8 + 4 + 8 + 8 + 4;
// Deflate codes at most 258 bytes in 2 bits: no stream expands more than this.
constexpr uint64_t kMaxDeflateRatio = 1032;
// Far above any map (the explored paper maze is ~3 MB): a header claiming more is corrupt.
constexpr uint64_t kMaxPayloadBytes = uint64_t{1} << 30;
// Config field count, block count and label count: the smallest valid payload.
constexpr uint64_t kMinPayloadBytes = 12;
// Per labelled voxel: i32 x 3, u16 label, u8 frontier, f32 confidence, f32 direction x 3; version
// 3: u16 detections, f32 first and last time; version 4: f32 origin x 3.
constexpr size_t kLabelledVoxelBytesV2 = 12 + 2 + 1 + 4 + 12;
constexpr size_t kLabelledVoxelBytesV3 = kLabelledVoxelBytesV2 + 2 + 4 + 4;
constexpr size_t kLabelledVoxelBytes = kLabelledVoxelBytesV3 + 12;

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    const size_t at = buf.size();
    buf.resize(at + sizeof(T));
    std::memcpy(buf.data() + at, &v, sizeof(T));
  }
  void putString(const std::string& s) {
    put(static_cast<uint32_t>(s.size()));
    buf.insert(buf.end(), s.begin(), s.end());
  }
  // Byte-planar float array.
  void putPlanar(const float* v, size_t count) {
    const size_t at = buf.size();
    buf.resize(at + 4 * count);
    for (size_t i = 0; i < count; ++i) {
      uint8_t b[4];
      std::memcpy(b, &v[i], 4);
      for (int k = 0; k < 4; ++k) buf[at + k * count + i] = b[k];
    }
  }
  std::vector<uint8_t> buf;
};

class Reader {
 public:
  Reader(const uint8_t* data, size_t size, const std::string& path)
      : data_(data), size_(size), path_(path) {}
  void need(size_t n, const char* what) const {
    if (size_ - pos_ < n)
      throw InputError(path_ + ": corrupt map file: payload ends inside " + std::string(what));
  }
  template <class T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, data_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string getString(const char* what) {
    const uint32_t n = get<uint32_t>(what);
    need(n, what);
    std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return s;
  }
  void getPlanar(float* v, size_t count, const char* what) {
    need(4 * count, what);
    for (size_t i = 0; i < count; ++i) {
      uint8_t b[4];
      for (int k = 0; k < 4; ++k) b[k] = data_[pos_ + k * count + i];
      std::memcpy(&v[i], b, 4);
    }
    pos_ += 4 * count;
  }
  bool atEnd() const { return pos_ == size_; }
  size_t remaining() const { return size_ - pos_; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
  std::string path_;
};

// Writes every MapConfig field through its visit() list.
struct ConfigWriter {
  Writer* w;
  uint32_t count = 0;
  void operator()(const char* name, double& v, const char*) {
    w->putString(name);
    w->put<uint8_t>(0);
    w->put(v);
    ++count;
  }
  void operator()(const char* name, int& v, const char*) {
    w->putString(name);
    w->put<uint8_t>(1);
    w->put<int32_t>(v);
    ++count;
  }
  void operator()(const char* name, bool& v, const char*) {
    w->putString(name);
    w->put<uint8_t>(2);
    w->put<uint8_t>(v ? 1 : 0);
    ++count;
  }
  void operator()(const char* name, std::string& v, const char*) {
    w->putString(name);
    w->put<uint8_t>(3);
    w->putString(v);
    ++count;
  }
};

// Assigns one stored field by name (unknown names from other builds are ignored).
struct ConfigSetter {
  std::string name;
  uint8_t type;
  double d = 0;
  int32_t i = 0;
  bool b = false;
  std::string s;
  bool matched = false;
  void operator()(const char* n, double& v, const char*) {
    if (name == n && type == 0) v = d, matched = true;
  }
  void operator()(const char* n, int& v, const char*) {
    if (name == n && type == 1) v = i, matched = true;
  }
  void operator()(const char* n, bool& v, const char*) {
    if (name == n && type == 2) v = b, matched = true;
  }
  void operator()(const char* n, std::string& v, const char*) {
    if (name == n && type == 3) v = s, matched = true;
  }
};

struct Header {
  uint32_t version;
  double voxel_size;
  uint32_t voxels_per_side;
  uint64_t raw_size, comp_size;
  uint32_t crc;
};

[[noreturn]] void corrupt(const std::string& path, const std::string& what) {
  throw InputError(path + ": corrupt map file (" + what + ")");
}

// Reads and checks the header, then the compressed payload: its size is checked against the file
// before a byte of it is read, and the declared uncompressed size against what those bytes can
// hold (so no corrupt header sizes an allocation).
std::vector<uint8_t> readCompressed(const std::string& path, Header* h) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open map file");
  in.seekg(0, std::ios::end);
  const std::streamoff end = in.tellg();
  in.seekg(0, std::ios::beg);
  if (end < 0 || !in) throw InputError(path + ": cannot read map file");
  const uint64_t file_size = static_cast<uint64_t>(end);
  uint8_t head[kHeaderBytes];
  const size_t head_size = static_cast<size_t>(std::min<uint64_t>(file_size, kHeaderBytes));
  if (!in.read(reinterpret_cast<char*>(head), static_cast<std::streamsize>(head_size)))
    throw InputError(path + ": cannot read map file");
  if (head_size < 8 || std::memcmp(head, kMagic, 8) != 0)
    throw InputError(path + ": not an ooe map file (bad magic)");
  if (head_size < kHeaderBytes)
    throw InputError(path + ": truncated map file (header is " + std::to_string(head_size) +
                     " of " + std::to_string(kHeaderBytes) + " bytes)");
  Reader hr(head + 8, kHeaderBytes - 8, path);
  h->version = hr.get<uint32_t>("header");
  if (h->version > kVersion)
    throw InputError(path + ": map format version " + std::to_string(h->version) +
                     " is newer than this ooe supports (version " + std::to_string(kVersion) +
                     "); use a newer ooe");
  if (h->version == 0) corrupt(path, "version 0");
  const double voxel_size = hr.get<double>("header");
  h->voxels_per_side = hr.get<uint32_t>("header");
  h->raw_size = hr.get<uint64_t>("header");
  h->comp_size = hr.get<uint64_t>("header");
  h->crc = hr.get<uint32_t>("header");
  if (!checkedNumber(voxel_size, &h->voxel_size, nullptr) || !(h->voxel_size > 0))
    corrupt(path, "header voxel size " + std::to_string(voxel_size));
  const uint64_t present = file_size - kHeaderBytes;
  if (present < h->comp_size)
    throw InputError(path + ": truncated map file (" + std::to_string(present) + " of " +
                     std::to_string(h->comp_size) + " payload bytes)");
  if (present > h->comp_size) corrupt(path, "trailing bytes after the payload");
  const std::string sizes = "declared uncompressed size " + std::to_string(h->raw_size);
  if (h->raw_size < kMinPayloadBytes)
    corrupt(path, sizes + " is below the smallest payload, " + std::to_string(kMinPayloadBytes));
  if (h->raw_size > kMaxPayloadBytes)
    corrupt(path, sizes + " exceeds the limit of " + std::to_string(kMaxPayloadBytes) + " bytes");
  if (h->raw_size > kMaxDeflateRatio * h->comp_size)
    corrupt(path, sizes + " is more than zlib's " + std::to_string(kMaxDeflateRatio) +
                      ":1 can hold in " + std::to_string(h->comp_size) + " compressed bytes");
  if (h->comp_size > compressBound(static_cast<uLong>(h->raw_size)))
    corrupt(path, "compressed size " + std::to_string(h->comp_size) + " exceeds zlib's bound for " +
                      std::to_string(h->raw_size) + " bytes");
  std::vector<uint8_t> comp(static_cast<size_t>(h->comp_size));
  if (!in.read(reinterpret_cast<char*>(comp.data()), static_cast<std::streamsize>(comp.size())))
    throw InputError(path + ": cannot read the map file's payload");
  return comp;
}

// Inflates exactly h.raw_size bytes. The buffer grows with the bytes the stream really yields
// (starting small, doubling), never to the declared size up front: a header whose size is wrong
// costs what the stream holds, and a stream that goes on past the declared size stops there.
std::vector<uint8_t> inflatePayload(const std::string& path, const std::vector<uint8_t>& comp,
                                    const Header& h) {
  std::vector<uint8_t> raw(static_cast<size_t>(std::min<uint64_t>(h.raw_size, 4 * comp.size())));
  z_stream zs{};
  if (inflateInit(&zs) != Z_OK) throw std::runtime_error(path + ": zlib inflateInit failed");
  zs.next_in = const_cast<Bytef*>(comp.data());
  zs.avail_in = static_cast<uInt>(comp.size());  // <= compressBound(kMaxPayloadBytes).
  uint8_t spare = 0;                             // Room for a byte past the declared size.
  int ret = Z_OK;
  for (;;) {
    const size_t done = zs.total_out;
    if (done == raw.size() && done < h.raw_size)
      raw.resize(static_cast<size_t>(std::min<uint64_t>(h.raw_size, 2 * raw.size() + 4096)));
    if (done < raw.size()) {
      zs.next_out = raw.data() + done;
      zs.avail_out = static_cast<uInt>(raw.size() - done);
    } else {
      zs.next_out = &spare;
      zs.avail_out = 1;
    }
    ret = inflate(&zs, Z_NO_FLUSH);
    if (ret != Z_OK || zs.total_out > h.raw_size) break;
  }
  const uint64_t produced = zs.total_out;
  const bool input_left = zs.avail_in != 0;
  inflateEnd(&zs);
  if (produced > h.raw_size)
    corrupt(path,
            "payload decodes to more than the declared " + std::to_string(h.raw_size) + " bytes");
  if (ret != Z_STREAM_END) corrupt(path, "compressed payload does not decode");
  if (produced != h.raw_size)
    corrupt(path, "payload decodes to " + std::to_string(produced) +
                      " bytes, the header declares " + std::to_string(h.raw_size));
  if (input_left) corrupt(path, "bytes after the compressed stream");
  return raw;
}

}  // namespace

namespace {

// Deflates a payload handed over in pieces straight into the file, with the CRC and sizes the
// header needs: memory stays at one block's payload and one output buffer, whatever the map's size
// (whole-payload buffers were about 13 MiB of a 40 x 40 m maze's peak). Level 1 with run-length
// matching only (Z_RLE): the byte planes of distances and weights are runs, not repeated strings
// (an explored 25 m maze's 2.7 MB payload took 24 ms / 1.65 MB against 42 ms / 1.57 MB with the
// default matcher). zlib's output does not depend on how its input is split, so the file is the
// same as one deflate call over the whole payload; any zlib inflate reads it.
class PayloadSink {
 public:
  explicit PayloadSink(std::ofstream* out) : out_(out), buf_(256 * 1024) {
    ok_ = deflateInit2(&zs_, 1, Z_DEFLATED, 15, 8, Z_RLE) == Z_OK;
  }
  ~PayloadSink() { deflateEnd(&zs_); }
  bool ok() const { return ok_ && out_->good(); }
  // Deflates `piece` and clears it.
  void add(std::vector<uint8_t>* piece) {
    if (!ok_ || piece->empty()) return;
    crc_ = crc32(crc_, piece->data(), static_cast<uInt>(piece->size()));
    raw_size_ += piece->size();
    zs_.next_in = piece->data();
    zs_.avail_in = static_cast<uInt>(piece->size());
    run(Z_NO_FLUSH);
    piece->clear();
  }
  void finish() {
    zs_.next_in = nullptr;
    zs_.avail_in = 0;
    run(Z_FINISH);
  }
  uint64_t rawSize() const { return raw_size_; }
  uint64_t compressedSize() const { return zs_.total_out; }
  uint32_t crc() const { return static_cast<uint32_t>(crc_); }

 private:
  void run(int flush) {
    for (;;) {
      zs_.next_out = buf_.data();
      zs_.avail_out = static_cast<uInt>(buf_.size());
      const int rc = deflate(&zs_, flush);
      if (rc == Z_STREAM_ERROR) {
        ok_ = false;
        return;
      }
      const size_t produced = buf_.size() - zs_.avail_out;
      out_->write(reinterpret_cast<const char*>(buf_.data()),
                  static_cast<std::streamsize>(produced));
      if (flush == Z_FINISH ? rc == Z_STREAM_END : (zs_.avail_in == 0 && zs_.avail_out != 0))
        return;
    }
  }
  std::ofstream* out_;
  z_stream zs_{};
  std::vector<uint8_t> buf_;
  uLong crc_ = crc32(0L, Z_NULL, 0);
  uint64_t raw_size_ = 0;
  bool ok_ = false;
};

}  // namespace

Status SemanticMap::save(const std::string& path) const {
  const Impl& m = *impl_;
  std::lock_guard<std::mutex> lock(m.save_mutex);
  const std::string tmp_path = path + ".tmp." + std::to_string(::getpid());
  std::ofstream out(tmp_path, std::ios::binary | std::ios::trunc);
  if (!out) return Status::Invalid(path + ": cannot open " + tmp_path + " for writing");
  const auto fail = [&](const std::string& what) {
    out.close();
    std::remove(tmp_path.c_str());
    return Status::Invalid(path + ": " + what);
  };
  // The header's sizes and CRC are known at the end: a placeholder now, rewritten then.
  const std::vector<char> placeholder(kHeaderBytes, 0);
  out.write(placeholder.data(), static_cast<std::streamsize>(placeholder.size()));
  PayloadSink sink(&out);
  if (!sink.ok()) return fail("zlib deflateInit2 failed");
  Writer w;
  {
    // Count first (the visitor needs a mutable config).
    MapConfig c = m.config;
    Writer fields;
    ConfigWriter cw{&fields};
    c.visit(cw);
    w.put<uint32_t>(cw.count);
    w.buf.insert(w.buf.end(), fields.buf.begin(), fields.buf.end());
  }
  // Blocks with observed voxels (weight > 0).
  std::vector<const Block*> sorted;
  for (const auto& [key, b] : m.blocks) {
    for (const TsdfVoxel& t : b->tsdf)
      if (t.weight > 0.f) {
        sorted.push_back(b.get());
        break;
      }
  }
  std::sort(sorted.begin(), sorted.end(), [](const Block* a, const Block* b) {
    return packIndex(a->index) < packIndex(b->index);
  });
  w.put<uint32_t>(static_cast<uint32_t>(sorted.size()));
  const size_t mask_bytes = static_cast<size_t>(m.n3 + 7) / 8;
  w.buf.reserve(16 + mask_bytes + static_cast<size_t>(m.n3) * 8);
  std::vector<float> dist, weight;
  dist.reserve(m.n3);
  weight.reserve(m.n3);
  std::vector<uint8_t> mask(mask_bytes);
  for (const Block* b : sorted) {
    w.put<int32_t>(b->index.x());
    w.put<int32_t>(b->index.y());
    w.put<int32_t>(b->index.z());
    dist.clear();
    weight.clear();
    std::fill(mask.begin(), mask.end(), 0);
    for (int i = 0; i < m.n3; ++i) {
      const TsdfVoxel& t = b->tsdf[i];
      if (!(t.weight > 0.f)) continue;
      mask[i >> 3] |= static_cast<uint8_t>(1u << (i & 7));
      dist.push_back(t.distance);
      weight.push_back(t.weight);
    }
    w.put<uint32_t>(static_cast<uint32_t>(dist.size()));
    w.buf.insert(w.buf.end(), mask.begin(), mask.end());
    w.putPlanar(dist.data(), dist.size());
    w.putPlanar(weight.data(), weight.size());
    sink.add(&w.buf);
  }
  const std::vector<LabelledVoxel> labelled = labelledVoxels();
  w.put<uint32_t>(static_cast<uint32_t>(labelled.size()));
  for (const LabelledVoxel& lv : labelled) {
    const SemanticVoxel* s = m.semanticAt(lv.index);
    w.put<int32_t>(lv.index.x());
    w.put<int32_t>(lv.index.y());
    w.put<int32_t>(lv.index.z());
    w.put<uint16_t>(s->label);
    w.put<uint8_t>(s->frontier);
    w.put<float>(s->confidence);
    for (float d : s->direction) w.put<float>(d);
    w.put<uint16_t>(s->detections);
    w.put<float>(s->first_s);
    w.put<float>(s->last_s);
    for (float o : s->origin) w.put<float>(o);
    if (w.buf.size() >= 64 * 1024) sink.add(&w.buf);
  }
  sink.add(&w.buf);
  sink.finish();
  if (!sink.ok()) return fail("zlib compression or write failed");

  Writer head;
  for (char c : kMagic) head.put(c);
  head.put<uint32_t>(kVersion);
  head.put<double>(m.r);
  head.put<uint32_t>(static_cast<uint32_t>(m.n));
  head.put<uint64_t>(sink.rawSize());
  head.put<uint64_t>(sink.compressedSize());
  head.put<uint32_t>(sink.crc());
  out.seekp(0);
  out.write(reinterpret_cast<const char*>(head.buf.data()),
            static_cast<std::streamsize>(head.buf.size()));
  out.close();
  if (!out) {
    std::remove(tmp_path.c_str());
    return Status::Invalid(path + ": write failed");
  }
  if (std::rename(tmp_path.c_str(), path.c_str()) != 0) {
    std::remove(tmp_path.c_str());
    return Status::Invalid(path + ": cannot rename " + tmp_path + " into place");
  }
  return Status::Ok();
}

SemanticMap SemanticMap::load(const std::string& path) { return read(path, nullptr); }

std::vector<LabelledVoxel> SemanticMap::loadLabelledVoxels(const std::string& path) {
  std::vector<LabelledVoxel> out;
  read(path, &out);
  return out;
}

SemanticMap SemanticMap::read(const std::string& path, std::vector<LabelledVoxel>* labels_only) {
  Header h;
  const std::vector<uint8_t> comp = readCompressed(path, &h);
  const std::vector<uint8_t> raw = inflatePayload(path, comp, h);
  if (static_cast<uint32_t>(crc32(0L, raw.data(), static_cast<uInt>(raw.size()))) != h.crc)
    corrupt(path, "CRC mismatch");

  Reader r(raw.data(), raw.size(), path);
  MapConfig config;
  const uint32_t fields = r.get<uint32_t>("config");
  // A field is at least a name length, a type and a one-byte value.
  if (fields > 1000 || fields > r.remaining() / 6) corrupt(path, "config field count");
  for (uint32_t f = 0; f < fields; ++f) {
    ConfigSetter s;
    s.name = r.getString("config");
    s.type = r.get<uint8_t>("config");
    switch (s.type) {
      case 0:
        if (!checkedNumber(r.get<double>("config"), &s.d, nullptr))
          corrupt(path, "config field " + s.name + " is not finite");
        break;
      case 1:
        s.i = r.get<int32_t>("config");
        break;
      case 2:
        s.b = r.get<uint8_t>("config") != 0;
        break;
      case 3:
        s.s = r.getString("config");
        break;
      default:
        corrupt(path, "config field type");
    }
    config.visit(s);
  }
  std::string why;
  if (!config.isValid(&why)) throw InputError(path + ": stored map config invalid: " + why);
  if (config.voxel_size_m != h.voxel_size ||
      static_cast<uint32_t>(config.voxels_per_side) != h.voxels_per_side)
    corrupt(path, "header and config disagree on the layout");

  SemanticMap map(config);
  Impl& m = *map.impl_;
  const size_t n3 = static_cast<size_t>(m.n3);
  const size_t mask_bytes = (n3 + 7) / 8;
  const uint32_t num_blocks = r.get<uint32_t>("block count");
  // Each block takes at least its index and its voxels (version 1) or its count and mask.
  const size_t min_block_bytes = 12 + (h.version == 1 ? 8 * n3 : 4 + mask_bytes);
  if (num_blocks > r.remaining() / min_block_bytes)
    corrupt(path, "block count " + std::to_string(num_blocks) + " needs at least " +
                      std::to_string(static_cast<uint64_t>(num_blocks) * min_block_bytes) +
                      " payload bytes, " + std::to_string(r.remaining()) + " remain");
  std::vector<float> dist, weight;
  std::vector<uint8_t> mask(num_blocks > 0 ? mask_bytes : 0);
  std::unordered_set<uint64_t> block_keys;
  block_keys.reserve(num_blocks);
  for (uint32_t k = 0; k < num_blocks; ++k) {
    BlockIndex bi;
    bi.x() = r.get<int32_t>("block index");
    bi.y() = r.get<int32_t>("block index");
    bi.z() = r.get<int32_t>("block index");
    if ((bi.array().abs() > (1 << 19)).any()) corrupt(path, "block index out of range");
    if (!block_keys.insert(packIndex(bi)).second)
      corrupt(path, "block (" + std::to_string(bi.x()) + ", " + std::to_string(bi.y()) + ", " +
                        std::to_string(bi.z()) + ") repeats");
    // Which voxels are stored: version 1 all n^3, version 2 a count and a bitmask.
    uint32_t count = static_cast<uint32_t>(n3);
    if (h.version == 1) {
      std::fill(mask.begin(), mask.end(), uint8_t{0xFF});
    } else {
      count = r.get<uint32_t>("TSDF block");
      if (count > n3) corrupt(path, "observed voxel count of a block");
      for (uint8_t& byte : mask) byte = r.get<uint8_t>("TSDF block mask");
      uint32_t set = 0;
      for (uint8_t byte : mask) set += static_cast<uint32_t>(__builtin_popcount(byte));
      if (set != count) corrupt(path, "block mask and count disagree");
    }
    // Both readers check the values (they accept the same files); only load() builds blocks.
    r.need(8 * static_cast<size_t>(count), "TSDF block");
    dist.resize(count);
    weight.resize(count);
    r.getPlanar(dist.data(), count, "TSDF block");
    r.getPlanar(weight.data(), count, "TSDF block");
    for (uint32_t j = 0; j < count; ++j)
      if (!std::isfinite(dist[j]) || !std::isfinite(weight[j]) || weight[j] < 0)
        corrupt(path, "non-finite TSDF value");
    if (labels_only != nullptr) continue;
    Block* b = m.allocate(bi);
    uint32_t j = 0;
    for (size_t i = 0; i < n3; ++i) {
      if (!(mask[i >> 3] & (1u << (i & 7)))) continue;
      b->tsdf[i].distance = dist[j];
      b->tsdf[i].weight = weight[j];
      ++j;
    }
  }
  const uint32_t num_labelled = r.get<uint32_t>("label count");
  const size_t label_bytes = h.version >= 4   ? kLabelledVoxelBytes
                             : h.version == 3 ? kLabelledVoxelBytesV3
                                              : kLabelledVoxelBytesV2;
  // The labels end the payload: their count must fill it exactly.
  if (static_cast<uint64_t>(num_labelled) * label_bytes != r.remaining())
    corrupt(path, "label count " + std::to_string(num_labelled) + " needs " +
                      std::to_string(static_cast<uint64_t>(num_labelled) * label_bytes) +
                      " payload bytes, " + std::to_string(r.remaining()) + " remain");
  std::unordered_set<uint64_t> label_keys;
  label_keys.reserve(num_labelled);
  if (labels_only != nullptr) labels_only->reserve(labels_only->size() + num_labelled);
  for (uint32_t k = 0; k < num_labelled; ++k) {
    Eigen::Vector3i v;
    v.x() = r.get<int32_t>("labelled voxel");
    v.y() = r.get<int32_t>("labelled voxel");
    v.z() = r.get<int32_t>("labelled voxel");
    if ((v.array().abs() > (1 << 20) - 64).any()) corrupt(path, "voxel index out of range");
    if (!label_keys.insert(packIndex(v)).second)
      corrupt(path, "labelled voxel (" + std::to_string(v.x()) + ", " + std::to_string(v.y()) +
                        ", " + std::to_string(v.z()) + ") repeats");
    SemanticVoxel s;
    s.label = r.get<uint16_t>("labelled voxel");
    s.frontier = r.get<uint8_t>("labelled voxel");
    s.confidence = r.get<float>("labelled voxel");
    for (float& d : s.direction) d = r.get<float>("labelled voxel");
    if (h.version >= 3) {
      s.detections = r.get<uint16_t>("labelled voxel");
      s.first_s = r.get<float>("labelled voxel");
      s.last_s = r.get<float>("labelled voxel");
    }
    if (h.version >= 4) {
      for (float& o : s.origin) o = r.get<float>("labelled voxel");
    } else {
      const Eigen::Vector3d c = m.centerOf(v);
      for (int i = 0; i < 3; ++i) s.origin[i] = static_cast<float>(c[i]) - s.direction[i];
    }
    if (s.label == 0) corrupt(path, "label 0 stored");
    if (!std::isfinite(s.confidence) || !std::isfinite(s.direction[0]) ||
        !std::isfinite(s.direction[1]) || !std::isfinite(s.direction[2]) ||
        !std::isfinite(s.first_s) || !std::isfinite(s.last_s) || !std::isfinite(s.origin[0]) ||
        !std::isfinite(s.origin[1]) || !std::isfinite(s.origin[2]))
      corrupt(path, "non-finite label value");
    // Unknown times are stored as -1; anything else below 0 is no time.
    if ((s.first_s < 0 && s.first_s != kNoTime) || (s.last_s < 0 && s.last_s != kNoTime))
      corrupt(path, "negative labelling time");
    if (labels_only != nullptr) {
      labels_only->push_back(m.labelledOf(v, s));
      continue;
    }
    SemanticVoxel* t = m.semanticW(v);
    m.findW(m.blockOf(v))->markLabelled(m.linearOf(v));  // Each voxel once (checked above).
    *t = s;
  }
  if (!r.atEnd()) corrupt(path, "unread payload bytes");
  // The ESDF is rebuilt at its first read (or now, with esdf_update = every_frame): the analysis
  // only counts labels.
  m.esdf_rebuild = true;
  m.esdf_stale.store(true, std::memory_order_release);
  if (m.config.esdf_update == "every_frame") m.syncEsdf();
  return map;
}

}  // namespace ooe::mapping
