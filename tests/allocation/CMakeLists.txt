# SPDX-License-Identifier: GPL-3.0-or-later
hq_test(test_wls_reference SOURCES test_wls_reference.c LIBS hq_allocation)
