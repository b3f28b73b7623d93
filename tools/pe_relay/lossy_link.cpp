#include "tools/pe_relay/lossy_link.hpp"

namespace pe::relay {

LossyLink::LossyLink(const FaultRates& rates, std::uint64_t seed) : rates_(rates), rng_(seed) {}

bool LossyLink::Chance(double p) {
  if (p <= 0.0) return false;
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p;
}

std::vector<Message> LossyLink::Push(Message m) {
  ++counters_.received;
  std::vector<Message> out;
  if (Chance(rates_.drop_p)) {
    ++counters_.dropped;
  } else if (!held_ && Chance(rates_.reorder_p)) {
    ++counters_.reordered;
    held_ = std::move(m);
    return out;  // passes after the next message
  } else {
    const bool twice = Chance(rates_.dup_p);
    out.push_back(m);
    if (twice) {
      ++counters_.duplicated;
      out.push_back(std::move(m));
    }
  }
  if (held_) {
    out.push_back(std::move(*held_));
    held_.reset();
  }
  counters_.forwarded += static_cast<std::int64_t>(out.size());
  return out;
}

std::optional<Message> LossyLink::Flush() {
  std::optional<Message> m = std::move(held_);
  held_.reset();
  if (m) ++counters_.forwarded;
  return m;
}

}  // namespace pe::relay
