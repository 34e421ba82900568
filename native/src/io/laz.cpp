// LAZ point clouds (compressed LAS 1.0-1.4, COPC too): the LAS header and point rules of
// las.cpp, the points decompressed by the vendored LASzip (native/third_party/laszip).
//
// LASzip trusts the file: a corrupt chunk table or layer size can make it allocate gigabytes
// or write past a buffer. Everything it will read is checked here first, against the file's
// size: the LASzip record, the chunk table and, for layered (LAS 1.4) compression, each
// chunk's layer sizes. Its decoders then only read from that checked, in-bounds data.
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "io/detail.hpp"
#include "semcollapse/errors.hpp"

// LASzip's own headers last: they define macros (TRUE, U32_MAX, ...).
#include <arithmeticdecoder.hpp>
#include <bytestreamin_array.hpp>
#include <integercompressor.hpp>
#include <laszip.hpp>
#include <laszip_api.h>
#include <lasreadpoint.hpp>

namespace semcollapse::detail {
namespace {

using Bytes = const std::string&;

constexpr std::size_t vlr_header_size = 54;  // LAS 1.4 R15, table 15
constexpr std::uint16_t laszip_record_id = 22204;
constexpr std::uint32_t variable_chunks = std::numeric_limits<std::uint32_t>::max();

template <class T>
T field(Bytes bytes, std::size_t at) {
  return load<T>(bytes.data() + at, false);
}

struct Reader {
  const std::string& path;
  Bytes bytes;
  const LasLayout& layout;
  InputError fail(const std::string& why) const { return InputError(path + ": " + why); }
};

/// The payload of the LASzip record ("laszip encoded", 22204) among the file's VLRs, copied:
/// LASzip reads it as aligned 16- and 32-bit words.
std::vector<std::uint8_t> laszip_record(const Reader& r) {
  std::size_t at = r.layout.header_size;
  for (std::uint32_t i = 0; i < r.layout.vlr_count; ++i) {
    const auto overrun = [&] {
      return r.fail("LAS variable-length record " + std::to_string(i) + " runs into the points");
    };
    if (at + vlr_header_size > r.layout.data_offset) throw overrun();
    const std::size_t length = field<std::uint16_t>(r.bytes, at + 20), data = at + vlr_header_size;
    if (data + length > r.layout.data_offset) throw overrun();
    const std::string user_id = r.bytes.substr(at + 2, 16).c_str();  // NUL-padded
    if (user_id == "laszip encoded" && field<std::uint16_t>(r.bytes, at + 18) == laszip_record_id)
      return {r.bytes.begin() + data, r.bytes.begin() + data + length};
    at = data + length;
  }
  throw r.fail("LAZ without its LASzip record (VLR 'laszip encoded', " + std::to_string(laszip_record_id) + ")");
}

/// Whether LASzip has a decoder for the item's version (LASreadPoint::setup, which leaves itself
/// half made, unsafe to destroy, when it has none).
bool decodable(const LASitem& item) {
  switch (item.type) {
    case LASitem::POINT10:
    case LASitem::GPSTIME11:
    case LASitem::RGB12:
    case LASitem::BYTE: return item.version == 1 || item.version == 2;
    case LASitem::WAVEPACKET13: return item.version == 1;
    case LASitem::WAVEPACKET14: return item.version == 3 || item.version == 4;
    default: return item.version >= 2 && item.version <= 4;  // POINT14, RGB14, RGBNIR14, BYTE14
  }
}

/// The LASzip record: what the points were compressed with, checked against the header.
/// Compressor 0 (points stored raw), 1 (pointwise), 2 (pointwise, chunked) for formats 0-5;
/// 0 or 3 (layered, chunked: LAS 1.4, COPC) for formats 6-10.
std::unique_ptr<LASzip> unpack_record(const Reader& r) {
  const std::vector<std::uint8_t> record = laszip_record(r);
  // 34 bytes, then 6 an item; LASzip trusts the item count it holds.
  if (record.size() < 40 || (record.size() - 34) % 6 != 0 ||
      load<std::uint16_t>(reinterpret_cast<const char*>(record.data()) + 32, false) != (record.size() - 34) / 6)
    throw r.fail("corrupt LASzip record (" + std::to_string(record.size()) + " bytes)");
  for (std::size_t at = 34; at < record.size(); at += 6) {  // LASzip stores these in an enum
    const auto type = load<std::uint16_t>(reinterpret_cast<const char*>(record.data()) + at, false);
    if (type > LASitem::BYTE14) throw r.fail("unsupported LAZ item type " + std::to_string(type));
  }
  auto laszip = std::make_unique<LASzip>();
  if (!laszip->unpack(record.data(), static_cast<int>(record.size())) || !laszip->check())
    throw r.fail("unsupported LAZ compression: " + std::string(laszip->get_error()));

  // The items must be the standard ones of the header's format and record length.
  LASzip standard;
  unsigned short count = 0;
  LASitem* items = nullptr;
  const bool known = standard.setup(&count, &items, static_cast<unsigned char>(r.layout.format),
                                    static_cast<unsigned short>(r.layout.record_length));
  const std::unique_ptr<LASitem[]> owned(items);
  bool same = known && count == laszip->num_items;
  for (unsigned short i = 0; same && i < count; ++i)
    same = items[i].type == laszip->items[i].type && items[i].size == laszip->items[i].size;
  if (!same)
    throw r.fail("LAZ items do not match point data format " + std::to_string(r.layout.format) + " of " +
                 std::to_string(r.layout.record_length) + " bytes");
  const unsigned short compressor = laszip->compressor;
  if (compressor == LASZIP_COMPRESSOR_NONE) return laszip;
  if ((compressor == LASZIP_COMPRESSOR_LAYERED_CHUNKED) != (r.layout.format >= 6))
    throw r.fail("unsupported LAZ compression: compressor " + std::to_string(compressor) +
                 " for point data format " + std::to_string(r.layout.format));
  for (unsigned short i = 0; i < count; ++i)
    if (!decodable(laszip->items[i]))
      throw r.fail("unsupported LAZ item " + std::string(laszip->items[i].get_name()) + " version " +
                   std::to_string(laszip->items[i].version));
  return laszip;
}

/// Where each chunk of compressed points starts (the last entry: where the last one ends),
/// and how many points each holds.
struct Chunks {
  std::vector<std::int64_t> starts;
  std::vector<std::uint64_t> counts;
};

/// The chunk table's position: the 8 bytes before the points, or the file's last 8 (-1 there).
std::uint64_t chunk_table_at(const Reader& r) {
  const std::size_t size = r.bytes.size(), points = r.layout.data_offset;
  if (size < points + 8) throw r.fail("truncated LAZ point data");
  std::int64_t at = field<std::int64_t>(r.bytes, points);
  if (at == -1) at = field<std::int64_t>(r.bytes, size - 8);
  if (at == static_cast<std::int64_t>(points))
    throw r.fail("LAZ without a chunk table (its writer was interrupted?)");
  if (at > static_cast<std::int64_t>(size) - 8)
    throw r.fail("truncated LAZ file: its chunk table at byte " + std::to_string(at) + " lies beyond its " +
                 std::to_string(size) + " bytes");
  if (at < static_cast<std::int64_t>(points) + 8)
    throw r.fail("corrupt LAZ chunk table position " + std::to_string(at));
  return static_cast<std::uint64_t>(at);
}

/// The chunk table (LAZ 1.4 R1, section 2.3), decoded as LASzip decodes it and checked: chunks
/// in order between the points' start and the table, with as many points as the header says.
Chunks read_chunk_table(const Reader& r, std::uint32_t chunk_size) {
  const auto corrupt = [&](const std::string& why) { return r.fail("corrupt LAZ chunk table: " + why); };
  const std::uint64_t at = chunk_table_at(r);
  const std::uint64_t first = r.layout.data_offset + 8, count = r.layout.count;
  if (field<std::uint32_t>(r.bytes, at) != 0) throw corrupt("unknown version");
  const std::uint32_t n = field<std::uint32_t>(r.bytes, at + 4);
  if (n == 0 || n > count || n > at - first) throw corrupt(std::to_string(n) + " chunks");
  Chunks chunks;
  chunks.starts.assign(n + 1, static_cast<std::int64_t>(first));
  chunks.counts.assign(n, 0);
  try {
    ByteStreamInArrayLE stream(reinterpret_cast<const U8*>(r.bytes.data()), static_cast<I64>(r.bytes.size()));
    stream.seek(static_cast<I64>(at + 8));
    ArithmeticDecoder decoder;
    decoder.init(&stream);
    IntegerCompressor integers(&decoder, 32, 2);
    integers.initDecompressor();
    // Each entry predicted from the previous one's value (not its running sum).
    std::uint32_t last_count = 0, last_size = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
      if (chunk_size == variable_chunks) chunks.counts[i] = last_count = integers.decompress(last_count, 0);
      last_size = integers.decompress(last_size, 1);
      chunks.starts[i + 1] = chunks.starts[i] + last_size;
    }
    decoder.done();
  } catch (int code) {  // LASzip throws EOF at the end of its input, 4711 for data no coder makes
    throw code == EOF ? r.fail("truncated LAZ file: its chunk table is cut short") : corrupt("bad coding");
  }
  std::uint64_t total = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (chunk_size != variable_chunks) chunks.counts[i] = std::min<std::uint64_t>(chunk_size, count - total);
    if (chunks.counts[i] == 0) throw corrupt("chunk " + std::to_string(i) + " holds no points");
    if (chunks.starts[i + 1] <= chunks.starts[i]) throw corrupt("chunk " + std::to_string(i) + " holds no bytes");
    total += chunks.counts[i];
  }
  if (chunks.starts[n] > static_cast<std::int64_t>(at)) throw corrupt("chunks run into the table");
  if (total != count)
    throw corrupt(std::to_string(n) + " chunks hold " + std::to_string(total) + " points, the header says " +
                  std::to_string(count));
  return chunks;
}

/// Layered compression: each chunk holds its first point raw, a point count, the byte size of
/// each layer, then the layers. The sizes must fit the chunk (LASzip adds them in 32 bits), and
/// the first layer (POINT14's returns and x, y: the first item's) is never empty.
void check_layers(const Reader& r, const LASzip& laszip, const Chunks& chunks) {
  std::size_t sizes = 0;
  for (unsigned short i = 0; i < laszip.num_items; ++i) {
    const LASitem& item = laszip.items[i];
    sizes += item.type == LASitem::POINT14 ? 9 : item.type == LASitem::RGBNIR14 ? 2
           : item.type == LASitem::BYTE14  ? item.size : 1;
  }
  const std::size_t fixed = r.layout.record_length + 4 + 4 * sizes;
  for (std::size_t c = 0; c + 1 < chunks.starts.size(); ++c) {
    const auto start = static_cast<std::uint64_t>(chunks.starts[c]);
    const auto length = static_cast<std::uint64_t>(chunks.starts[c + 1]) - start;
    const std::uint64_t table = start + r.layout.record_length + 4;  // the layer sizes
    std::uint64_t layers = 0;
    for (std::size_t i = 0; i < sizes && fixed <= length; ++i)
      layers += field<std::uint32_t>(r.bytes, table + 4 * i);
    if (fixed > length || layers > length - fixed || field<std::uint32_t>(r.bytes, table) < 4)
      throw r.fail("corrupt LAZ chunk " + std::to_string(c) + ": its layer sizes do not fit its " +
                   std::to_string(length) + " bytes");
  }
}

/// Where LASzip's readers put each item, as its own laszip_read_point does (laszip_dll.cpp).
std::vector<U8*> item_pointers(const LASzip& laszip, laszip_point& point, std::vector<U8>& extra_bytes) {
  std::vector<U8*> items(laszip.num_items);
  for (unsigned short i = 0; i < laszip.num_items; ++i) {
    switch (laszip.items[i].type) {
      case LASitem::POINT10:
      case LASitem::POINT14: items[i] = reinterpret_cast<U8*>(&point.X); break;
      case LASitem::GPSTIME11: items[i] = reinterpret_cast<U8*>(&point.gps_time); break;
      case LASitem::RGB12:
      case LASitem::RGB14:
      case LASitem::RGBNIR14: items[i] = reinterpret_cast<U8*>(point.rgb); break;
      case LASitem::WAVEPACKET13:
      case LASitem::WAVEPACKET14: items[i] = point.wave_packet; break;
      default:  // BYTE, BYTE14: the extra bytes, the last item
        extra_bytes.resize(laszip.items[i].size);
        items[i] = extra_bytes.data();
    }
  }
  return items;
}

/// The points, decompressed: positions, classes and flags only (layered compression skips the rest).
void decode(const Reader& r, const LASzip& laszip, const NoiseMask& noise, PointCloud& cloud) {
  const U32 selective = laszip.compressor == LASZIP_COMPRESSOR_LAYERED_CHUNKED
                            ? LASZIP_DECOMPRESS_SELECTIVE_CHANNEL_RETURNS_XY | LASZIP_DECOMPRESS_SELECTIVE_Z |
                                  LASZIP_DECOMPRESS_SELECTIVE_CLASSIFICATION | LASZIP_DECOMPRESS_SELECTIVE_FLAGS
                            : LASZIP_DECOMPRESS_SELECTIVE_ALL;
  LASreadPoint reader(selective);
  if (!reader.setup(laszip.num_items, laszip.items, &laszip))
    throw r.fail("unsupported LAZ item versions");
  ByteStreamInArrayLE stream(reinterpret_cast<const U8*>(r.bytes.data()), static_cast<I64>(r.bytes.size()));
  stream.seek(static_cast<I64>(r.layout.data_offset));
  reader.init(&stream);

  laszip_point point{};
  std::vector<U8> extra_bytes;
  const std::vector<U8*> items = item_pointers(laszip, point, extra_bytes);
  const bool legacy = r.layout.format <= 5;
  const auto failed = [&](std::uint64_t i) {
    const char* why = reader.error();
    return r.fail("corrupt LAZ point data at point " + std::to_string(i) + " of " +
                  std::to_string(r.layout.count) + (why ? std::string(" (") + why + ")" : std::string()));
  };
  for (std::uint64_t i = 0; i < r.layout.count; ++i) {
    if (!reader.read(items.data())) throw failed(i);  // it catches what its decoders throw
    add_las_point(cloud, r.layout, noise, {point.X, point.Y, point.Z},
                  legacy ? point.classification : point.extended_classification,
                  point.withheld_flag != 0);  // both decoders set it, for formats 6-10 too
  }
  if (!reader.check_end()) throw failed(r.layout.count);
}

}  // namespace

PointCloud read_laz_points(const std::string& path, const std::string& bytes, const PointReadOptions& options) {
  const LasLayout layout = parse_las_header(path, bytes);
  const Reader reader{path, bytes, layout};
  if (bytes.size() <= layout.data_offset) throw reader.fail("truncated LAZ file: no point data");
  const std::unique_ptr<LASzip> laszip = unpack_record(reader);
  const unsigned short compressor = laszip->compressor;
  if (compressor == LASZIP_COMPRESSOR_POINTWISE_CHUNKED || compressor == LASZIP_COMPRESSOR_LAYERED_CHUNKED) {
    const Chunks chunks = read_chunk_table(reader, laszip->chunk_size ? laszip->chunk_size : variable_chunks);
    if (compressor == LASZIP_COMPRESSOR_LAYERED_CHUNKED) check_layers(reader, *laszip, chunks);
  }
  // Room for as many points as the data could hold at 256 a byte (1M identical points take 8 KB):
  // a header's count alone gets no memory.
  PointCloud cloud = start_las_cloud(path, layout, options, (bytes.size() - layout.data_offset) * 256);
  decode(reader, *laszip, noise_mask(options), cloud);
  return cloud;
}

}  // namespace semcollapse::detail
