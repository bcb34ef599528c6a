# Immersed boundary (issue 6): Peskin cosine delta, interpolation with the wall ghost rule,
# spreading as a fixed-order gather, marker update (Euler / RK4).
rbc_add_test(test_ibm SOURCES
  test_delta_cosine4.cpp
  test_ibm_interpolation.cpp
  test_ibm_spreading.cpp
  test_ibm_node_update.cpp
  test_tiled_gather.cpp)
