// The belief message's cells (BELIEF_<ID>): a whole arena map, noisy as a belief seen through
// noisy rays, fits in one LCM datagram and comes back cell for cell; a corrupt message is refused.

#include "common/belief_code.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <random>

#include "common/map_io.hpp"

namespace pe {
namespace {

// LCM 1.3.1 fragments a message above 64 kB (its datagram size, headers included).
constexpr int kLcmFragmentBytes = 64 * 1024;

int EncodedSize(const pe::belief_map_t& m) { return static_cast<int>(m.getEncodedSize()); }

// The arena (600 x 600 cells), every cell seen, and one cell in 20 seen wrongly (another state).
OccupancyGrid NoisyArena() {
  OccupancyGrid g = LoadMap(PE_SOURCE_DIR "/maps/arena.yaml").grid;
  std::mt19937 rng(15);
  std::bernoulli_distribution wrong(0.05);
  std::uniform_int_distribution<int> other(1, 2);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (wrong(rng)) {
        g.Set(x, y, static_cast<Cell>((static_cast<int>(g.At(x, y)) + other(rng)) % 3));
      }
    }
  }
  return g;
}

pe::belief_map_t WithMessageFields(pe::belief_map_t m) {
  m.nonce = 1;
  m.utime = 2;
  m.robot_id = "P1";
  return m;
}

TEST(BeliefCode, NoisyFullySeenArenaFitsOneLcmDatagramAndDecodesToTheSameGrid) {
  const OccupancyGrid g = NoisyArena();
  ASSERT_EQ(g.width() * g.height(), 360000);
  const pe::belief_map_t m = WithMessageFields(EncodeBelief(g));
  EXPECT_LT(EncodedSize(m), kLcmFragmentBytes);
  // (Messages.TelemetryAndBeliefMap round-trips the message through the wire format.)
  const std::optional<OccupancyGrid> decoded = DecodeBelief(m);
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->cells(), g.cells());
  EXPECT_EQ(decoded->width(), g.width());
  EXPECT_EQ(decoded->resolution_m(), g.resolution_m());
  EXPECT_TRUE(decoded->origin() == g.origin());
}

TEST(BeliefCode, RefusesCellsThatAreNotExactlyTheGrid) {
  OccupancyGrid g(30, 17, 0.1, Vec2(-1, 2), Cell::kUnknown);
  for (int i = 0; i < 30; ++i) g.Set(i, i % 17, i % 3 == 0 ? Cell::kOccupied : Cell::kFree);
  const pe::belief_map_t good = EncodeBelief(g);
  ASSERT_TRUE(DecodeBelief(good));
  EXPECT_EQ(DecodeBelief(good)->cells(), g.cells());
  const auto refused = [&](auto change) {
    pe::belief_map_t m = good;
    change(m);
    m.num_bytes = static_cast<std::int32_t>(m.cells_zlib.size());
    return !DecodeBelief(m).has_value();
  };
  EXPECT_TRUE(refused([](pe::belief_map_t& m) { m.height = 16; }));  // more cells than the grid
  EXPECT_TRUE(refused([](pe::belief_map_t& m) { m.height = 18; }));  // fewer
  EXPECT_TRUE(refused([](pe::belief_map_t& m) { m.width = 0; }));
  EXPECT_TRUE(refused([](pe::belief_map_t& m) { m.resolution_m = 0; }));
  EXPECT_TRUE(refused([](pe::belief_map_t& m) { m.cells_zlib.pop_back(); }));    // cut short
  EXPECT_TRUE(refused([](pe::belief_map_t& m) { m.cells_zlib.push_back(0); }));  // bytes after it
  EXPECT_TRUE(refused([](pe::belief_map_t& m) { m.cells_zlib[m.cells_zlib.size() / 2] ^= 0x55; }));
  // A width * height no stream of this size can inflate to: refused before allocating it.
  EXPECT_TRUE(refused([](pe::belief_map_t& m) { m.width = m.height = 1 << 30; }));
  // A valid stream of a value that is not a cell state.
  EXPECT_TRUE(refused([](pe::belief_map_t& m) {
    std::vector<Bytef> cells(30 * 17, 3);
    uLongf n = compressBound(static_cast<uLong>(cells.size()));
    m.cells_zlib.assign(n, 0);
    ASSERT_EQ(compress(m.cells_zlib.data(), &n, cells.data(), static_cast<uLong>(cells.size())),
              Z_OK);
    m.cells_zlib.resize(n);
  }));
}

}  // namespace
}  // namespace pe
