#pragma once
// Decoding an LCM message from bytes off the bus or a log. lcm-gen 1.3.1's decode trusts the
// length and count fields it reads: a string length of 0 or less, or a negative array count,
// throws std::length_error (from assign/resize), and a count too large to allocate throws
// std::bad_alloc, out of the LCM callback, which ended the process. Found by the fuzzers
// (tests/fuzz/corpus/{sim_command,agent_frame}/crash-*). Such a payload is undecodable.

#include <new>
#include <stdexcept>

namespace pe {

// decode()'s result: the bytes read, or -1 when the payload does not decode.
template <typename Msg>
int DecodeUntrusted(Msg& msg, const void* data, int size) {
  try {
    return msg.decode(data, 0, size);
  } catch (const std::length_error&) {
    return -1;
  } catch (const std::bad_alloc&) {
    return -1;
  }
}

}  // namespace pe
