# SPDX-License-Identifier: GPL-3.0-or-later
hq_test(test_wls_reference SOURCES test_wls_reference.c LIBS hq_allocation)
hq_test(test_rpi_comparison SOURCES test_rpi_comparison.c LIBS hq_allocation)
hq_test(test_alloc_bad_input SOURCES test_alloc_bad_input.c LIBS hq_allocation)
hq_test(test_allocation_law SOURCES test_allocation_law.c LIBS hq_allocation hq_sim hq_trim)
hq_test(test_horizon_routes SOURCES test_horizon_routes.c LIBS hq_allocation)
hq_test(test_horizon_bad_input SOURCES test_horizon_bad_input.c LIBS hq_allocation)
hq_test(test_horizon_wls SOURCES test_horizon_wls.c LIBS hq_allocation)
# The horizon optimum never above a causal per-step allocator under the same limits (a lower bound).
hq_test(test_horizon_lower_bound SOURCES test_horizon_lower_bound.c LIBS hq_allocation)
# No allocation in hq_horizon_solve on a made workspace (the linker's --wrap for hqkit, SuiteSparse's hooks for CHOLMOD).
hq_test(test_horizon_no_alloc SOURCES test_horizon_no_alloc.c LIBS hq_allocation)
target_link_options(test_horizon_no_alloc PRIVATE -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc)
