# Closed-form theories in core/analytic/: the small-deformation SAOS theory of a dilute capsule
# suspension (test_capsule_saos.cpp). Quick (milliseconds).
rbc_add_test(test_analytic SOURCES test_capsule_saos.cpp)
