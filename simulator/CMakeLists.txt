# pe_sim: the world, physics, sensors, clocks and the LCM bridge.
