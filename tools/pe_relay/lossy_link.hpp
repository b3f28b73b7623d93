#pragma once
// The fault model of pe_relay, kept apart from LCM so that it can be tested: for each message
// that crosses one direction of the relay it decides to drop it, pass it, pass it twice, or hold
// it back and pass it after the next one (reordering). Seeded, so a run can be repeated.

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace pe::relay {

struct FaultRates {
  double drop_p = 0.0;
  double dup_p = 0.0;
  double reorder_p = 0.0;
};

struct Message {
  std::string channel;
  std::string payload;
};

struct LinkCounters {
  std::int64_t received = 0;
  std::int64_t forwarded = 0;  // messages published, duplicates included
  std::int64_t dropped = 0;
  std::int64_t duplicated = 0;
  std::int64_t reordered = 0;
};

class LossyLink {
 public:
  LossyLink(const FaultRates& rates, std::uint64_t seed);

  // The messages to publish now, in order, for one message received.
  std::vector<Message> Push(Message m);
  // A held message whose follower did not come in time (the caller decides when); empty when
  // nothing is held.
  std::optional<Message> Flush();
  bool holding() const { return held_.has_value(); }
  const LinkCounters& counters() const { return counters_; }

 private:
  bool Chance(double p);

  const FaultRates rates_;
  std::mt19937_64 rng_;
  std::optional<Message> held_;
  LinkCounters counters_;
};

}  // namespace pe::relay
