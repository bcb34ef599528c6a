rbc_add_test(test_coupling SOURCES test_coupled_step.cpp test_capsule_validation.cpp test_checkpoint.cpp
                            test_cell_update_cycle.cpp test_retraction.cpp)
