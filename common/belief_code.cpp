#include "common/belief_code.hpp"

#include <zlib.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace pe {
namespace {

// Deflate codes at most 258 bytes in 2 bits: no stream inflates to more than 1032 times its size.
// Bounding the claimed cell count by it keeps a corrupt width * height from allocating gigabytes.
constexpr std::int64_t kMaxInflateRatio = 1032;

}  // namespace

pe::belief_map_t EncodeBelief(const OccupancyGrid& grid) {
  pe::belief_map_t m{};
  m.width = grid.width();
  m.height = grid.height();
  m.resolution_m = grid.resolution_m();
  m.origin_x = grid.origin().x();
  m.origin_y = grid.origin().y();
  // Z_RLE: the grid is long runs of one state, which deflate's run matches code as tightly as
  // its full string search (within 10 % on the arena) at a third of the time.
  z_stream z{};
  if (deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15, 8, Z_RLE) != Z_OK) {
    throw std::runtime_error("belief map: zlib deflateInit2 failed");
  }
  const auto& cells = grid.cells();
  const uLong raw = static_cast<uLong>(cells.size());
  m.cells_zlib.resize(deflateBound(&z, raw));
  z.next_in = const_cast<Bytef*>(reinterpret_cast<const Bytef*>(cells.data()));
  z.avail_in = static_cast<uInt>(raw);
  z.next_out = m.cells_zlib.data();
  z.avail_out = static_cast<uInt>(m.cells_zlib.size());
  const int rc = deflate(&z, Z_FINISH);
  const uLong written = z.total_out;
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw std::runtime_error("belief map: zlib deflate failed");
  m.cells_zlib.resize(written);
  m.num_bytes = static_cast<std::int32_t>(written);
  return m;
}

std::optional<OccupancyGrid> DecodeBelief(const pe::belief_map_t& msg) {
  if (msg.width <= 0 || msg.height <= 0 || !(msg.resolution_m > 0.0) ||
      !std::isfinite(msg.resolution_m) || !std::isfinite(msg.origin_x) ||
      !std::isfinite(msg.origin_y) || msg.num_bytes <= 0 ||
      static_cast<std::size_t>(msg.num_bytes) != msg.cells_zlib.size()) {
    return std::nullopt;
  }
  const std::int64_t total = static_cast<std::int64_t>(msg.width) * msg.height;
  if (total > kMaxInflateRatio * msg.num_bytes) return std::nullopt;
  std::vector<Bytef> raw(static_cast<std::size_t>(total));
  uLongf raw_len = static_cast<uLongf>(raw.size());
  uLong in_len = static_cast<uLong>(msg.num_bytes);
  // Z_OK only for one complete stream that fits; then exactly `total` cells and no bytes after it.
  if (uncompress2(raw.data(), &raw_len, msg.cells_zlib.data(), &in_len) != Z_OK ||
      raw_len != raw.size() || in_len != static_cast<uLong>(msg.num_bytes)) {
    return std::nullopt;
  }
  OccupancyGrid grid(msg.width, msg.height, msg.resolution_m, Vec2(msg.origin_x, msg.origin_y));
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] > static_cast<Bytef>(Cell::kOccupied)) return std::nullopt;
    grid.Set(static_cast<int>(i % static_cast<std::size_t>(msg.width)),
             static_cast<int>(i / static_cast<std::size_t>(msg.width)), static_cast<Cell>(raw[i]));
  }
  return grid;
}

}  // namespace pe
