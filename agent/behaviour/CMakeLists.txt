# pe_behaviour: the pursuer's and the evader's behaviour layers (paper sections IV and V):
# visibility (Algorithm 3), motion prediction (Algorithm 4) and the mode state machines. Pure
# algorithms: no LCM, no OpenCV, time passed in, seeded RNGs.
add_library(pe_behaviour STATIC visibility.cpp smart_seeding.cpp prediction.cpp modes.cpp pursuer.cpp evader.cpp
  frontier.cpp naive_pursuer.cpp
  direct_evader.cpp hiding.cpp)
target_link_libraries(pe_behaviour PUBLIC pe_common)
