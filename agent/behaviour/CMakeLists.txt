# pe_behaviour: the pursuer's and the evader's behaviour layers (paper sections IV and V):
# visibility (Algorithm 3), motion prediction (Algorithm 4) and the mode state machines. Pure
# algorithms: no LCM, no OpenCV, time passed in, seeded RNGs.
# Visibility is split by job (see visibility.hpp): the distance field, the ray march (its AVX2 code
# carries target("avx2") attributes and is picked at run time: no per-file flags), seed placement
# and the seed choice.
add_library(pe_behaviour STATIC visibility.cpp visibility_field.cpp visibility_march.cpp
  visibility_seeds.cpp smart_seeding.cpp prediction.cpp modes.cpp pursuer.cpp evader.cpp
  frontier.cpp naive_pursuer.cpp
  direct_evader.cpp hiding.cpp)
target_link_libraries(pe_behaviour PUBLIC pe_common)
