# Run after lcm-gen on the generated headers (cmake -DDIR=<include>/pe -P patch_decode.cmake).
# lcm-gen 1.3.1's decode checks a string's length field only against the bytes left: a length of
# 0 makes assign(len - 1) throw, and INT_MIN makes len - 1 overflow (undefined behaviour, then a
# read of 2 GB past the buffer). Found by the fuzzers (tests/fuzz/corpus/sim_command/crash-*):
# a length below 1 (the terminating NUL is counted) is rejected as undecodable.
file(GLOB headers "${DIR}/*.hpp")
foreach(h ${headers})
  file(READ "${h}" text)
  string(REGEX REPLACE "if\\(__([a-z_0-9]+)_len__ > maxlen - pos\\) return -1;"
         "if(__\\1_len__ < 1 || __\\1_len__ > maxlen - pos) return -1;" text "${text}")
  file(WRITE "${h}" "${text}")
endforeach()
