#pragma once
// LCM multicast loops a process's own publications back to it: the relay must not forward what
// it has just published on a side back across. It remembers, per side, the messages it published
// there (a count per content hash) and swallows one received copy for each.

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <unordered_map>

namespace pe::relay {

class EchoFilter {
 public:
  void Published(const std::string& channel, const std::string& payload) {
    ++pending_[Key(channel, payload)];
  }
  // True when this message is the echo of one of ours (and forgets that one copy).
  bool IsEcho(const std::string& channel, std::string_view payload) {
    const auto it = pending_.find(Key(channel, payload));
    if (it == pending_.end()) return false;
    if (--it->second == 0) pending_.erase(it);
    return true;
  }
  std::size_t pending() const { return pending_.size(); }

 private:
  static std::size_t Key(const std::string& channel, std::string_view payload) {
    const std::size_t h = std::hash<std::string_view>{}(payload);
    return h ^ (std::hash<std::string>{}(channel) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2));
  }
  std::unordered_map<std::size_t, int> pending_;
};

}  // namespace pe::relay
