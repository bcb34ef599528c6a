# The fast CPU backend (cpu/) against the reference: bit for bit on awkward sizes, every tau and
# force variant, BGK and TRT, 1 and 2 threads; its SIMD packs against the scalar core calls.
if(RBC_HAVE_FAST_CPU)
  rbc_add_test(test_cpu SOURCES test_fast_lbm.cpp test_simd_pack.cpp test_gather_spreading.cpp LIBS rbc_cpu)
endif()
